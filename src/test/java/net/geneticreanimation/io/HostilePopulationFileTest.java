package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Malformed population and genome files, one kind per case: each is refused with
 * {@code file:line: problem}, naming the line where the problem is.
 */
class HostilePopulationFileTest {
    private static final String HEADER = PopulationFile.HEADER;
    private static final String WEIGHTS = String.join(" ", Collections.nCopies(Blueprint.ORIGINAL.genomeLength(), "0.5"));

    @TempDir
    Path temp;

    /** A header for {@code population} worms and the lines after it. */
    private static String file(String population, String... lines) {
        return HEADER + population + "\n25\n" + String.join("\n", lines) + "\n";
    }

    private static String individual(String fitness) {
        return fitness + " " + WEIGHTS;
    }

    private static String withWeight(String weight) {
        return "1.0 " + weight + " " + String.join(" ", Collections.nCopies(Blueprint.ORIGINAL.genomeLength() - 1, "0.5"));
    }

    static Stream<Arguments> malformed() {
        return Stream.of(
                Arguments.of("empty file", "", 1, "file is empty"),
                Arguments.of("binary junk", "\u0000\u00ff\u0001PK\u0003\u0004junk\n", 1,
                        "expected header comment line 1 of 3 starting with '#', found '??"),
                Arguments.of("header only", "#\n#\n", 3, "truncated: expected the three comment lines"),
                Arguments.of("population not a number", HEADER + "ten\n25\n", 4,
                        "population size is not a whole number: 'ten'"),
                Arguments.of("population zero", file("0"), 4, "population size 0 is outside 1..100000"),
                Arguments.of("negative population", file("-3"), 4, "population size -3 is outside 1..100000"),
                Arguments.of("absurd population", file("2000000000"), 4,
                        "population size 2000000000 is outside 1..100000"),
                Arguments.of("huge population", file("99999999999999999999999"), 4,
                        "population size is not a whole number"),
                Arguments.of("population as a decimal", file("1e3"), 4, "population size is not a whole number: '1e3'"),
                Arguments.of("genotype not a square", HEADER + "1\n24\n", 5,
                        "genotype size 24 is not a square N x N"),
                Arguments.of("genotype of another creature", HEADER + "1\n16\n", 5,
                        "genotype size 16 does not fit the animal's brain, which needs 25 weights"),
                Arguments.of("absurd genotype", HEADER + "1\n100000000\n", 5, "genotype size 100000000 is outside 1..10000"),
                Arguments.of("weight Infinity", file("1", withWeight("Infinity")), 6,
                        "weight 1 is not a finite decimal number: 'Infinity'"),
                Arguments.of("weight NaN", file("1", withWeight("NaN")), 6, "weight 1 is not a finite decimal number: 'NaN'"),
                Arguments.of("weight overflowing a double", file("1", withWeight("1e400")), 6,
                        "weight 1 is not a finite decimal number: '1e400'"),
                Arguments.of("weight with a huge exponent", file("1", withWeight("1e99999")), 6,
                        "weight 1 is not a finite decimal number"),
                Arguments.of("weight beyond [-1, 1]", file("1", withWeight("1.0000001")), 6,
                        "weight 1 is outside [-1, 1]: 1.0000001"),
                Arguments.of("hexadecimal weight", file("1", withWeight("0x1p-1")), 6,
                        "weight 1 is not a finite decimal number: '0x1p-1'"),
                Arguments.of("weight with a type suffix", file("1", withWeight("0.5d")), 6,
                        "weight 1 is not a finite decimal number: '0.5d'"),
                Arguments.of("fitness Infinity", file("1", individual("Infinity")), 6,
                        "fitness is not a finite decimal number: 'Infinity'"),
                Arguments.of("too few weights", file("1", "1.0 0.5 0.5"), 6,
                        "expected 26 numbers (fitness and 25 weights), found 3"),
                Arguments.of("too many weights", file("1", individual("1.0") + " 0.5"), 6,
                        "expected 26 numbers (fitness and 25 weights), found 27"),
                Arguments.of("truncated population", file("3", individual("1.0"), individual("2.0")), 8,
                        "truncated: the header announces 3 individuals, found 2"),
                Arguments.of("more individuals than announced", file("1", individual("1.0"), individual("2.0")), 7,
                        "more individuals than the 1 the header announces"),
                Arguments.of("blank line among individuals", file("2", individual("1.0"), "", individual("2.0")), 7,
                        "empty line where an individual was expected"),
                Arguments.of("comma decimal separator", file("1", withWeight("0,5")), 6,
                        "weight 1 is not a finite decimal number: '0,5'"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("malformed")
    void aMalformedFileIsRefusedWithItsLineAndProblem(String name, String text, int line, String problem)
            throws IOException {
        Path file = temp.resolve("population.txt");
        Files.writeString(file, text, StandardCharsets.ISO_8859_1);
        assertThatThrownBy(() -> PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength()))
                .isInstanceOf(InputFileException.class)
                .hasMessageStartingWith(file + ":" + line + ": " + problem)
                .hasMessageNotContaining("\n");
    }

    private static String validText(int population, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        List<Individual> individuals = Stream.generate(() -> new Individual(
                Genome.random(Blueprint.ORIGINAL.genomeLength(), random), Score.of(random.nextDouble(-100, 100))))
                .limit(population).toList();
        return PopulationFile.format(individuals);
    }

    @Test
    void windowsLineEndingsTrailingWhiteSpaceAndAByteOrderMarkLoadAsTheOriginal() throws Exception {
        String text = validText(4, 1);
        Path plain = temp.resolve("plain.txt");
        Files.writeString(plain, text);
        Path windows = temp.resolve("windows.txt");
        Files.writeString(windows, "\ufeff" + text.replace("\n", " \t\r\n") + "\r\n  \r\n",
                StandardCharsets.UTF_8);
        assertThat(PopulationFile.read(windows, Blueprint.ORIGINAL.genomeLength())).isEqualTo(PopulationFile.read(plain, Blueprint.ORIGINAL.genomeLength()));
    }

    /** A file of {@code head} followed by {@code tail} written {@code times} times. */
    private Path repeated(String name, String head, String tail, int times) throws IOException {
        Path file = temp.resolve(name);
        try (Writer writer = Files.newBufferedWriter(file, StandardCharsets.ISO_8859_1)) {
            writer.write(head);
            for (int i = 0; i < times; i++) {
                writer.write(tail);
            }
        }
        return file;
    }

    @Test
    void aLineWithoutEndIsRefusedBeforeItFillsMemory() throws IOException {
        Path file = repeated("one-long-line.txt", HEADER + "1\n25\n", "0.5 ", PopulationFile.MAX_LINE_CHARS / 4 + 1);
        assertThatThrownBy(() -> PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength()))
                .isInstanceOf(InputFileException.class)
                .hasMessage(file + ":6: line is longer than " + PopulationFile.MAX_LINE_CHARS
                        + " characters; this is not a population file");
    }

    @Test
    void millionsOfTrailingBlankLinesAreIgnored() throws Exception {
        Path file = repeated("blank-tail.txt", validText(2, 2), "\n", 2_000_000);
        assertThat(PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength())).hasSize(2);
    }

    @Test
    void millionsOfIndividualsBeyondTheAnnouncedOnesAreRefusedAtTheFirst() throws IOException {
        Path file = repeated("long-tail.txt", validText(2, 3), "0 0\n", 1_000_000);
        assertThatThrownBy(() -> PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength()))
                .hasMessage(file + ":8: more individuals than the 2 the header announces");
    }

    @Test
    void aFileLargerThanAnyPopulationIsRefusedWithoutReadingIt() throws IOException {
        Path file = temp.resolve("huge.txt");
        try (RandomAccessFile sparse = new RandomAccessFile(file.toFile(), "rw")) {
            sparse.setLength(PopulationFile.MAX_FILE_BYTES + 1);
        }
        assertThatThrownBy(() -> PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength()))
                .isInstanceOf(InputFileException.class)
                .hasMessage(file + ": is too large for a population file (" + (PopulationFile.MAX_FILE_BYTES + 1) + " bytes; at most "
                        + PopulationFile.MAX_FILE_BYTES + ")");
    }

    @Test
    void aFolderOrAMissingFileIsNamedAsSuch() {
        assertThatThrownBy(() -> PopulationFile.read(temp, Blueprint.ORIGINAL.genomeLength()))
                .hasMessage(temp + ": is a folder, not a population file");
        Path missing = temp.resolve("missing.txt");
        assertThatThrownBy(() -> PopulationFile.read(missing, Blueprint.ORIGINAL.genomeLength()))
                .hasMessage(missing + ": no such file");
    }

    @Test
    void aRecordedNanFitnessOfTheOriginalProgramLoads() throws Exception {
        Path file = temp.resolve("original.txt");
        Files.writeString(file, file("1", individual("NaN")));
        assertThat(PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength()).get(0).recordedFitness()).isNaN();
    }
}
