package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import net.geneticreanimation.evolution.Genome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** The creature card: written, read back the same, and every changed or hostile card refused with its line. */
class CreatureCardTest {
    @TempDir
    Path folder;

    private static CreatureCard worm() {
        RunConfig config = RunConfig.defaults();
        return new CreatureCard("Rolling Rita", "found on a quiet night", config,
                Genome.random(config.genomeLength(), new SplittableRandom(5)), 412.25);
    }

    private static CreatureCard quadruped() throws Exception {
        RunConfig config = RunConfig.from(SettingsFile.defaults().with(Setting.BODY, "quadruped", "test")
                .with(Setting.EVOLVE_BODY, "true", "test"));
        return new CreatureCard("Quad", "", config, Genome.random(config.genomeLength(), new SplittableRandom(6)),
                Double.NaN);
    }

    private Path write(String name, String text) throws IOException {
        return Files.write(folder.resolve(name), text.getBytes(StandardCharsets.ISO_8859_1));
    }

    /** {@code text}, which holds no checksum line, closed with a right one: how a card's checksum is made. */
    static String sealed(String text) {
        return text + CreatureCard.CHECKSUM_PREFIX
                + CreatureCard.sha256(text.getBytes(StandardCharsets.ISO_8859_1)) + "\n";
    }

    /** A worm's card without its checksum line. */
    private static String unsealed() {
        String text = worm().format("1.2.3");
        return text.substring(0, text.lastIndexOf(CreatureCard.CHECKSUM_PREFIX));
    }

    @Test
    void aCardReadsBackAsItWasWritten() throws Exception {
        for (CreatureCard card : new CreatureCard[] {worm(), quadruped()}) {
            Path file = folder.resolve(card.name() + ".creature");
            card.write(file, "1.2.3");

            CreatureCard read = CreatureCard.read(file);

            assertThat(read.format("1.2.3")).isEqualTo(card.format("1.2.3"));
            assertThat(read.genome()).isEqualTo(card.genome());
            assertThat(read.config()).isEqualTo(card.config());
            assertThat(Double.compare(read.recordedFitness(), card.recordedFitness())).isZero();
            assertThat(read.name()).isEqualTo(card.name());
            assertThat(read.note()).isEqualTo(card.note());
        }
    }

    @Test
    void theBodyTravelsInlineAndEverySettingIsOnItsOwnLine() throws Exception {
        String text = quadruped().format("1.2.3");

        assertThat(text).contains("\nbody=quadruped: part torso ").contains("\nevolve-body=true\n");
        for (Setting<?> setting : Setting.values()) {
            assertThat(text).contains("\n" + setting.key() + "=");
        }
        assertThat(text).endsWith("\n").containsOnlyOnce(CreatureCard.CHECKSUM_PREFIX);
    }

    @Test
    void aNameAndNoteOutsideAsciiTravelAsUtf8() throws Exception {
        CreatureCard card = new CreatureCard("Wurm über Äpfel", "très vite — 速い", RunConfig.defaults(),
                worm().genome(), 1.5);
        Path file = folder.resolve("w.creature");
        card.write(file, "1");

        assertThat(CreatureCard.read(file).name()).isEqualTo("Wurm über Äpfel");
        assertThat(CreatureCard.read(file).note()).isEqualTo("très vite — 速い");
    }

    @Test
    void everyByteEditedAloneIsRefused() throws Exception {
        byte[] card = worm().format("1.2.3").getBytes(StandardCharsets.UTF_8);
        for (int i = 0; i < card.length; i++) {
            byte[] edited = card.clone();
            edited[i] = (byte) (edited[i] == '1' ? '2' : edited[i] == '\n' ? ' ' : '1');
            Path file = Files.write(folder.resolve("edited.creature"), edited);

            assertThatThrownBy(() -> CreatureCard.read(file)).as("byte %d", i)
                    .isInstanceOf(InputFileException.class).hasMessageStartingWith(file + ":");
        }
    }

    @Test
    void aChangedCardNamesItsChecksumLine() throws Exception {
        String text = worm().format("1.2.3").replace("gravity=10.0", "gravity=10.5");
        Path file = write("changed.creature", text);

        assertThatThrownBy(() -> CreatureCard.read(file)).hasMessage(file + ":" + text.lines().count()
                + ": the checksum does not match the card: it was changed or damaged after it was written (a card is"
                + " checked byte for byte; carry it as a binary file)");
    }

    @Test
    void aCardWithWindowsLineEndingsIsRefusedNotMisread() throws Exception {
        Path file = write("crlf.creature", worm().format("1").replace("\n", "\r\n"));

        assertThatThrownBy(() -> CreatureCard.read(file)).isInstanceOf(InputFileException.class)
                .hasMessageContaining("checksum");
    }

    static Stream<Arguments> hostileCards() {
        String card = unsealed();
        int genomeLine = lineOf(card, "genome=");
        int nameLine = lineOf(card, "name=");
        int last = (int) card.lines().count() + 1;
        String genome = card.lines().filter(l -> l.startsWith("genome=")).findFirst().orElseThrow();
        String shorter = genome.substring(0, genome.lastIndexOf(' '));
        return Stream.of(
                Arguments.of("a newer card format", card.replace("card=1", "card=2"), lineOf(card, "card="),
                        "card format 2 is newer than this program reads (1); replay it with the program version that"
                                + " wrote it"),
                Arguments.of("a newer model", card.replace("\nmodel=3\n", "\nmodel=99\n").replace("gravity=",
                        "terrain=hills\ngravity="), lineOf(card, "model="), "written for model version '99', but this"
                        + " program simulates model versions 1, 2, 3 only; replay or resume it with the program version"
                        + " that wrote it"),
                Arguments.of("a genome too short for its body", card.replace(genome, shorter), genomeLine,
                        "the genome has 24 genes, but its body and brain need 25 (segments=5, inputs=height, "
                                + "free-nodes=1: 5 nodes)"),
                Arguments.of("no genome line", card.replace(genome + "\n", ""), last - 1,
                        "no 'genome=' line; a card holds the lines card, name, note, fitness, genome, every setting"
                                + " and a checksum (docs/cards.md)"),
                Arguments.of("no name line", card.replaceFirst("name=[^\n]*\n", ""), last - 1,
                        "no 'name=' line; a card holds the lines card, name, note, fitness, genome, every setting"
                                + " and a checksum (docs/cards.md)"),
                Arguments.of("no gravity line", card.replaceFirst("gravity=[^\n]*\n", ""), last - 1,
                        "no 'gravity=' line; a card holds every setting that affects its life (card format 1)"),
                Arguments.of("a gene that is not a number", card.replace(genome, genome.replaceFirst("=[^ ]+",
                        "=abc")), genomeLine, "weight 1 is not a finite decimal number: 'abc'"),
                Arguments.of("a gene that is not finite", card.replace(genome, genome.replaceFirst("=[^ ]+",
                        "=Infinity")), genomeLine, "weight 1 is not a finite decimal number: 'Infinity'"),
                Arguments.of("a NaN gene", card.replace(genome, genome.replaceFirst(" [^ ]+ ", " NaN ")),
                        genomeLine, "weight 2 is not a finite decimal number: 'NaN'"),
                Arguments.of("a gene out of range", card.replace(genome, genome.replaceFirst("=[^ ]+", "=1.5")),
                        genomeLine, "weight 1 is outside [-1, 1]: 1.5"),
                Arguments.of("a hexadecimal gene", card.replace(genome, genome.replaceFirst("=[^ ]+", "=0x1p-1")),
                        genomeLine, "weight 1 is not a finite decimal number: '0x1p-1'"),
                Arguments.of("a fitness that is not finite", card.replace("fitness=412.25", "fitness=Infinity"),
                        lineOf(card, "fitness="), "fitness is not a finite decimal number: 'Infinity'"),
                Arguments.of("a line set twice", card.replace("fitness=412.25", "fitness=412.25\nfitness=1"),
                        lineOf(card, "fitness=") + 1, "'fitness' is set twice"),
                Arguments.of("a setting set twice", card.replace("gravity=10.0", "gravity=10.0\ngravity=9"),
                        lineOf(card, "gravity=") + 1, "'gravity' is set twice"),
                Arguments.of("an unknown setting", card.replace("gravity=10.0", "gravity=10.0\nwind=3"),
                        lineOf(card, "gravity=") + 1, "unknown setting 'wind'"),
                Arguments.of("a setting out of range", card.replace("gravity=10.0", "gravity=-4"),
                        lineOf(card, "gravity="), "gravity must be in [0.0, 1000.0], was -4.0"),
                Arguments.of("a line that is no setting", card.replace("gravity=10.0", "gravity=10.0\nrubbish"),
                        lineOf(card, "gravity=") + 1, "expected key=value, found 'rubbish'"),
                Arguments.of("an empty name", card.replace("name=Rolling Rita", "name="), nameLine,
                        "a card's name must not be empty"),
                Arguments.of("a name with a control character", card.replace("Rolling Rita", "Rolling\u0007Rita"),
                        nameLine, "a card's name must be one line, without control characters"),
                Arguments.of("a name that is not UTF-8", card.replace("Rolling Rita", "Rolling \u00ffRita"), nameLine,
                        "is not UTF-8 text"),
                Arguments.of("binary junk", card.replace("gravity=10.0", "\u0000\u0001\u00fe\u00ff"),
                        lineOf(card, "gravity="), "expected key=value, found '????'"));
    }

    private static int lineOf(String text, String start) {
        java.util.List<String> lines = text.lines().toList();
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).startsWith(start)) {
                return i + 1;
            }
        }
        throw new AssertionError("no line " + start);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("hostileCards")
    void aHostileCardIsRefusedWithItsLineAndProblem(String name, String text, int line, String problem)
            throws IOException {
        Path file = write("hostile.creature", sealed(text));

        assertThatThrownBy(() -> CreatureCard.read(file)).hasMessage(file + ":" + line + ": " + problem);
    }

    @Test
    void aCardWithoutAChecksumIsRefusedAtItsLastLine() throws IOException {
        String text = unsealed();
        Path file = write("open.creature", text);

        assertThatThrownBy(() -> CreatureCard.read(file)).hasMessageStartingWith(file + ":" + text.lines().count()
                + ": the last line must be the checksum");
    }

    @Test
    void anEmptyFileAFolderAndAHugeFileAreRefused() throws IOException {
        Path empty = write("empty.creature", "");
        Path huge = write("huge.creature", "#".repeat((int) CreatureCard.MAX_BYTES + 1));
        Path dir = Files.createDirectory(folder.resolve("dir.creature"));

        assertThatThrownBy(() -> CreatureCard.read(empty)).hasMessage(empty + ":1: file is empty");
        assertThatThrownBy(() -> CreatureCard.read(huge)).hasMessageStartingWith(huge + ": is too large for a"
                + " creature card");
        assertThatThrownBy(() -> CreatureCard.read(dir)).hasMessage(dir + ": is a folder, not a creature card");
    }

    @Test
    void aCardLoadsAsASavedGenomeWithItsOwnSettingsOnly() throws Exception {
        Path file = folder.resolve("w.creature");
        worm().write(file, "1");
        // A run's settings beside it change nothing: the card holds its own.
        Files.writeString(folder.resolve(RunFolder.SETTINGS), "gravity=3\n");

        SavedGenome saved = SavedGenome.load(file, Optional.empty(), Optional.empty());

        assertThat(saved.config()).isEqualTo(worm().config());
        assertThat(saved.genome()).isEqualTo(worm().genome());
        assertThatThrownBy(() -> SavedGenome.load(file, Optional.of(1), Optional.empty()))
                .hasMessage(file + ": a creature card holds 1 individual; index 1 is outside 0..0");
        assertThatThrownBy(() -> SavedGenome.load(file, Optional.empty(), Optional.of(folder.resolve("x"))))
                .isInstanceOf(InvalidSettingException.class).hasMessageStartingWith("--config: ");
    }

    @Test
    void aNameOrNoteThatCannotBeWrittenIsRefusedBeforeAnything() {
        assertThat(CreatureCard.whyNotName("two\nlines")).isNotNull();
        assertThat(CreatureCard.whyNotName("x".repeat(CreatureCard.MAX_NAME + 1))).isNotNull();
        assertThat(CreatureCard.whyNotNote("x".repeat(CreatureCard.MAX_NOTE + 1))).isNotNull();
        assertThat(CreatureCard.whyNotName("Rita")).isNull();
        assertThatThrownBy(() -> new CreatureCard(" ", "", RunConfig.defaults(), worm().genome(), 1))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
