package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PopulationFileTest {
    @TempDir
    Path dir;

    private static List<Individual> randomIndividuals(int count, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        List<Individual> individuals = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            Score score = i == 1 ? Score.failure() : Score.of(random.nextDouble(-500, 5000));
            individuals.add(new Individual(Genome.random(25, random), score));
        }
        return individuals;
    }

    /** 25 weights as the original printed them, each followed by a space. */
    private static String weights(String weight) {
        return (weight + " ").repeat(25);
    }

    private Path write(String name, String text) throws IOException {
        Path file = dir.resolve(name);
        Files.writeString(file, text, StandardCharsets.ISO_8859_1);
        return file;
    }

    @Test
    void writesTheOriginalFormatExactly() {
        Individual one = new Individual(new Genome(new double[] {0.5, -1.0, 0.125, 1.0E-5}), Score.of(412.3779));
        assertThat(PopulationFile.format(List.of(one))).isEqualTo(
                "#   populationeSize\n#   genotypeSize\n# * fitness genotype\n1\n4\n412.3779 0.5 -1.0 0.125 1.0E-5 \n");
    }

    @Test
    void roundTripKeepsEveryBitOfFitnessAndWeights() throws Exception {
        List<Individual> individuals = randomIndividuals(10, 4);
        Path file = dir.resolve("generation-0.txt");
        PopulationFile.write(file, individuals);
        List<PopulationFile.Entry> entries = PopulationFile.read(file, 25);
        assertThat(entries).hasSize(10);
        for (int i = 0; i < 10; i++) {
            assertThat(entries.get(i).genome()).isEqualTo(individuals.get(i).genome());
            assertThat(Score.fromRecorded(entries.get(i).recordedFitness())).isEqualTo(individuals.get(i).score());
        }
    }

    @Test
    void readsAHandWrittenFileOfTheOriginalProgramWithNaNAndWindowsLineEndings() throws Exception {
        String text = "#   populationeSize\r\n#   genotypeSize\r\n# * fitness genotype\r\n2\r\n25\r\n"
                + "412.3779 " + weights("0.1234") + "\r\n"
                + "NaN " + weights("-0.98") + "  \r\n";
        List<PopulationFile.Entry> entries = PopulationFile.read(write("original.txt", text), 25);
        assertThat(entries.get(0).recordedFitness()).isEqualTo(412.3779);
        assertThat(entries.get(0).genome().gene(24)).isEqualTo(0.1234);
        assertThat(entries.get(1).recordedFitness()).isNaN();
        assertThat(entries.get(1).genome().gene(0)).isEqualTo(-0.98);
    }

    @Test
    void acceptsTrailingBlankLines() throws Exception {
        String text = PopulationFile.HEADER + "1\n25\n1.0 " + weights("0.5") + "\n\n  \n";
        assertThat(PopulationFile.read(write("blank.txt", text), 25)).hasSize(1);
    }

    private void assertRejected(String text, String expectedMessage) throws IOException {
        Path file = write("bad.txt", text);
        assertThatThrownBy(() -> PopulationFile.read(file, 25))
                .isInstanceOf(InputFileException.class)
                .hasMessage(file + expectedMessage);
    }

    @Test
    void rejectsAnEmptyFile() throws Exception {
        assertRejected("", ":1: file is empty");
    }

    @Test
    void rejectsAMissingHeader() throws Exception {
        assertRejected("10\n25\n", ":1: expected header comment line 1 of 3 starting with '#', found '10'");
    }

    @Test
    void rejectsABadNumber() throws Exception {
        assertRejected(PopulationFile.HEADER + "1\n25\n12.x " + weights("0.5") + "\n",
                ":6: fitness is not a finite decimal number: '12.x'");
    }

    @Test
    void rejectsAWrongCountOfWeights() throws Exception {
        assertRejected(PopulationFile.HEADER + "1\n25\n1.0 0.5 0.5\n",
                ":6: expected 26 numbers (fitness and 25 weights), found 3");
    }

    @Test
    void rejectsSizesThatDisagreeWithTheLines() throws Exception {
        String line = "1.0 " + weights("0.5") + "\n";
        assertRejected(PopulationFile.HEADER + "2\n25\n" + line + line + line,
                ":8: more individuals than the 2 the header announces");
    }

    @Test
    void rejectsATruncatedFile() throws Exception {
        assertRejected(PopulationFile.HEADER + "3\n25\n1.0 " + weights("0.5") + "\n",
                ":7: truncated: the header announces 3 individuals, found 1");
    }

    @Test
    void rejectsANonSquareGenotype() throws Exception {
        assertRejected(PopulationFile.HEADER + "1\n24\n", ":5: genotype size 24 is not a square N x N (the brain is fully connected)");
    }

    @Test
    void rejectsAGenotypeThatDoesNotFitTheWorm() throws Exception {
        assertRejected(PopulationFile.HEADER + "1\n16\n", ":5: genotype size 16 does not fit the animal's brain, which needs 25 weights");
    }

    @Test
    void rejectsNaNOrInfiniteWeightsAndInfiniteFitness() throws Exception {
        assertRejected(PopulationFile.HEADER + "1\n25\n1.0 NaN " + weights("0.5").substring(4) + "\n",
                ":6: weight 1 is not a finite decimal number: 'NaN'");
        assertRejected(PopulationFile.HEADER + "1\n25\nInfinity " + weights("0.5") + "\n",
                ":6: fitness is not a finite decimal number: 'Infinity'");
        assertRejected(PopulationFile.HEADER + "1\n25\n1e999 " + weights("0.5") + "\n",
                ":6: fitness is not a finite decimal number: '1e999'");
    }

    @Test
    void rejectsWeightsOutsideTheGenotypeRange() throws Exception {
        assertRejected(PopulationFile.HEADER + "1\n25\n1.0 1.5 " + weights("0.5").substring(4) + "\n",
                ":6: weight 1 is outside [-1, 1]: 1.5");
    }

    @Test
    void rejectsAbsurdSizes() throws Exception {
        assertRejected(PopulationFile.HEADER + "-3\n25\n", ":4: population size -3 is outside 1..100000");
        assertRejected(PopulationFile.HEADER + "99999999999999999999\n25\n",
                ":4: population size is not a whole number: '99999999999999999999'");
    }

    @Test
    void reportsAMissingFileWithoutALine() {
        Path missing = dir.resolve("nope.txt");
        assertThatThrownBy(() -> PopulationFile.read(missing, 25)).hasMessage(missing + ": no such file");
    }
}
