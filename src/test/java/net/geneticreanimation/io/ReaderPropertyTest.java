package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.Consumer;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;
import net.jqwik.api.statistics.Statistics;
import net.jqwik.api.statistics.StatisticsCoverage;

/**
 * The readers against random and mutated files: whatever the bytes, a reader either loads the
 * file (and then what it gives is valid) or refuses it with one line {@code file:line: problem};
 * it never throws anything else. Seeded, so a failure reproduces; remove the seed locally to
 * explore further.
 */
class ReaderPropertyTest {
    private static final Pattern ONE_LINE_PROBLEM = Pattern.compile("[^\\n]+?(:\\d+)?: [^\\n]+");
    /** Characters that make numbers and lines go wrong in interesting ways. */
    private static final String NASTY = "0123456789-+.eE \t\n\r#NaIfinty,x\u0000\u00ff=";
    private static final List<String> NASTY_TOKENS = List.of("NaN", "Infinity", "-Infinity", "1e400", "-0",
            "99999999999999999999", "1.0000001", "0x1p3", "1d", "", " ", "\r\n", "\n\n", "#", "=", "\u0000");

    private static final String LOADED = "loaded";
    private static final String REFUSED = "refused";
    /** The mutations must reach both outcomes, or the property would say little. */
    private static final Consumer<StatisticsCoverage> BOTH_OUTCOMES = coverage -> {
        coverage.check(LOADED).count(n -> n > 0);
        coverage.check(REFUSED).count(n -> n > 0);
    };

    private static Path folder;

    @BeforeContainer
    static void makeFolder() throws IOException {
        folder = Files.createTempDirectory("reader-property");
    }

    @AfterContainer
    static void removeFolder() throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            for (Path file : files.toList()) {
                Files.delete(file);
            }
        }
        Files.delete(folder);
    }

    private static Path write(byte[] bytes) {
        try {
            Path file = Files.createTempFile(folder, "input", ".txt");
            Files.write(file, bytes);
            return file;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Property(tries = 200, seed = "20091")
    void thePopulationReaderLoadsOrRefusesRandomBytes(@ForAll("randomBytes") byte[] bytes) {
        checkPopulationReader(bytes);
    }

    @Property(tries = 600, seed = "20092")
    void thePopulationReaderLoadsOrRefusesMutatedFiles(@ForAll("mutatedPopulationFiles") String text) {
        Statistics.collect(checkPopulationReader(text.getBytes(StandardCharsets.ISO_8859_1)));
        Statistics.coverage(BOTH_OUTCOMES);
    }

    @Property(tries = 200, seed = "20093")
    void theSettingsReaderLoadsOrRefusesRandomBytes(@ForAll("randomBytes") byte[] bytes) {
        checkSettingsReader(bytes);
    }

    @Property(tries = 600, seed = "20094")
    void theSettingsReaderLoadsOrRefusesMutatedFiles(@ForAll("mutatedSettingsFiles") String text) {
        Statistics.collect(checkSettingsReader(text.getBytes(StandardCharsets.ISO_8859_1)));
        Statistics.coverage(BOTH_OUTCOMES);
    }

    @Property(tries = 200, seed = "20095")
    void theCardReaderLoadsOrRefusesRandomBytes(@ForAll("randomBytes") byte[] bytes) {
        checkCardReader(bytes);
    }

    /** Edited, then sealed with a right checksum, so that the edits reach the reader past the checksum. */
    @Property(tries = 600, seed = "20096")
    void theCardReaderLoadsOrRefusesMutatedCardsWithARightChecksum(@ForAll("mutatedCards") String text) {
        Statistics.collect(checkCardReader(CreatureCardTest.sealed(text).getBytes(StandardCharsets.ISO_8859_1)));
        Statistics.coverage(BOTH_OUTCOMES);
    }

    /** @return "loaded" or "refused" */
    private static String checkCardReader(byte[] bytes) {
        Path file = write(bytes);
        try {
            CreatureCard card = CreatureCard.read(file);
            assertThat(card.genome().length()).isEqualTo(card.config().genomeLength());
            assertThat(CreatureCard.whyNotName(card.name())).isNull();
            assertThat(Double.isInfinite(card.recordedFitness())).isFalse();
            return LOADED;
        } catch (InputFileException | InvalidSettingException e) {
            assertOneLineProblem(e, file);
            return REFUSED;
        }
    }

    @Provide
    Arbitrary<String> mutatedCards() {
        String card = new CreatureCard("Rita", "a note", RunConfig.defaults(), Genome.random(
                Blueprint.ORIGINAL.genomeLength(), new SplittableRandom(7)), 12.5).format("1.0.0");
        return mutated(Arbitraries.just(card.substring(0, card.lastIndexOf(CreatureCard.CHECKSUM_PREFIX))));
    }

    /** @return "loaded" or "refused" */
    private static String checkPopulationReader(byte[] bytes) {
        Path file = write(bytes);
        try {
            List<PopulationFile.Entry> entries = PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength());
            assertThat(entries).isNotEmpty();
            for (PopulationFile.Entry entry : entries) {
                assertThat(entry.genome().length()).isEqualTo(Blueprint.ORIGINAL.genomeLength());
                assertThat(Double.isInfinite(entry.recordedFitness())).isFalse();
            }
            return LOADED;
        } catch (InputFileException e) {
            assertOneLineProblem(e, file);
            return REFUSED;
        }
    }

    /** @return "loaded" or "refused" */
    private static String checkSettingsReader(byte[] bytes) {
        Path file = write(bytes);
        try {
            RunConfig config = RunConfig.from(SettingsFile.defaults().overriddenBy(SettingsFile.read(file)));
            assertThat(config.generations()).isPositive();
            return LOADED;
        } catch (InputFileException | InvalidSettingException e) {
            assertOneLineProblem(e, file);
            return REFUSED;
        }
    }

    private static void assertOneLineProblem(Exception e, Path file) {
        assertThat(e.getMessage()).startsWith(file.toString()).matches(ONE_LINE_PROBLEM);
    }

    @Provide
    Arbitrary<byte[]> randomBytes() {
        return Arbitraries.bytes().array(byte[].class).ofMaxSize(3000);
    }

    @Provide
    Arbitrary<String> mutatedPopulationFiles() {
        Arbitrary<String> valid = Combinators.combine(Arbitraries.integers().between(1, 6), Arbitraries.longs())
                .as(ReaderPropertyTest::validPopulation);
        return mutated(valid);
    }

    @Provide
    Arbitrary<String> mutatedSettingsFiles() {
        return mutated(Arbitraries.just(SettingsFile.format(RunConfig.defaults(), "1.0.0")));
    }

    private static String validPopulation(int size, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        return PopulationFile.format(Stream.generate(() -> new Individual(Genome.random(Blueprint.ORIGINAL.genomeLength(), random),
                Score.of(random.nextDouble(-1000, 1000)))).limit(size).toList());
    }

    /** {@code valid} after 1 to 4 random edits: a character replaced, a span cut, a line doubled, a token put in. */
    private static Arbitrary<String> mutated(Arbitrary<String> valid) {
        Arbitrary<List<long[]>> edits = Arbitraries.longs().array(long[].class).ofSize(3).list().ofMinSize(1).ofMaxSize(4);
        return Combinators.combine(valid, edits).as(ReaderPropertyTest::applyEdits);
    }

    private static String applyEdits(String text, List<long[]> edits) {
        StringBuilder s = new StringBuilder(text);
        for (long[] edit : edits) {
            int at = (int) Math.floorMod(edit[1], (long) s.length() + 1);
            int kind = (int) Math.floorMod(edit[0], 4L);
            switch (kind) {
                case 0 -> {
                    if (at < s.length()) {
                        s.setCharAt(at, NASTY.charAt((int) Math.floorMod(edit[2], (long) NASTY.length())));
                    }
                }
                case 1 -> s.delete(at, Math.min(s.length(), at + (int) Math.floorMod(edit[2], 40L)));
                case 2 -> {
                    int start = s.lastIndexOf("\n", Math.max(0, at - 1)) + 1;
                    int end = s.indexOf("\n", at);
                    String line = s.substring(start, end < 0 ? s.length() : end + 1);
                    s.insert(start, line.repeat(1 + (int) Math.floorMod(edit[2], 3L)));
                }
                default -> s.insert(at, NASTY_TOKENS.get((int) Math.floorMod(edit[2], (long) NASTY_TOKENS.size())));
            }
        }
        return s.toString();
    }
}
