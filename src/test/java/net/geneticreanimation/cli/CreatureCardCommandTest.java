package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import net.geneticreanimation.io.CreatureCard;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** {@code replay --save-card}, {@code replay CARD} and {@code evolve --from-card}, through the command line. */
class CreatureCardCommandTest {
    private static final Path RECORDINGS = Path.of("recordings");

    @TempDir
    Path folder;

    static Stream<String> recordings() throws IOException {
        try (Stream<Path> all = Files.list(RECORDINGS)) {
            return all.filter(p -> Files.isRegularFile(p.resolve("best.txt"))).map(p -> p.getFileName().toString())
                    .sorted().toList().stream();
        }
    }

    private Path cardOf(String recording) {
        Path card = folder.resolve(recording + CreatureCard.EXTENSION);
        Result saved = run("replay", RECORDINGS.resolve(recording).resolve("best.txt").toString(), "--save-card",
                card.toString());
        assertThat(saved.exitCode()).as(saved.err()).isZero();
        return card;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("recordings")
    void everyRecordingSavedAsACardReplaysExactly(String recording) throws Exception {
        Path card = cardOf(recording);

        Result replayed = run("replay", card.toString(), "--headless", "--check");

        assertThat(replayed.exitCode()).as(replayed.out() + replayed.err()).isZero();
        assertThat(replayed.out()).contains("settings: the card's own").contains("exact match");
        assertThat(CreatureCard.read(card).name()).isEqualTo(recording);
        assertThat(CreatureCard.read(card).recordedFitness()).isEqualTo(SavedGenome.load(RECORDINGS.resolve(
                recording).resolve("best.txt"), Optional.empty(), Optional.empty()).recordedFitness());
    }

    @Test
    void aCardCarriedAloneToAnEmptyFolderReplaysExactlyThere() throws Exception {
        Path alone = Files.createDirectory(folder.resolve("elsewhere"));
        Files.copy(cardOf("quadruped"), alone.resolve("q.creature"));
        assertThat(Files.list(alone).toList()).hasSize(1);
        Path logs = folder.resolve("logs");

        // A program of its own whose working folder holds the card and nothing else: no run, no config.
        List<String> command = GeneticReanimation.javaCommand("replay", "q.creature", "--headless", "--check");
        Files.createDirectories(logs);
        Process process = new ProcessBuilder(command).directory(alone.toFile())
                .redirectOutput(logs.resolve("out.txt").toFile()).redirectError(logs.resolve("err.txt").toFile())
                .start();
        assertThat(process.waitFor(5, TimeUnit.MINUTES)).isTrue();

        assertThat(process.exitValue()).as(Files.readString(logs.resolve("err.txt"))).isZero();
        assertThat(Files.readString(logs.resolve("out.txt"))).contains("exact match");
        assertThat(Files.list(alone).toList()).hasSize(1);
    }

    @Test
    void aCardEditedByOneByteIsRefusedAndNothingIsWritten() throws Exception {
        Path card = cardOf("roller");
        byte[] bytes = Files.readAllBytes(card);
        int at = new String(bytes, StandardCharsets.ISO_8859_1).indexOf("lifespan=4000") + "lifespan=".length();
        bytes[at] = '5';
        Files.write(card, bytes);
        Path out = folder.resolve("again.creature");

        Result result = run("replay", card.toString(), "--headless", "--check", "--save-card", out.toString());

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).startsWith(card + ":" + new String(bytes, StandardCharsets.ISO_8859_1)
                .lines().count() + ": the checksum does not match the card").doesNotContain("\n");
        assertThat(out).doesNotExist();
    }

    @Test
    void indexPicksOneIndividualOfAPopulationWithTheNameAndNoteGiven() throws Exception {
        Path runFolder = SmallRuns.evolve("--seed", "4", "--population", "5", "--generations", "2", "--lifespan",
                "200", "--threads", "1").into(folder.resolve("run"));
        Path population = runFolder.resolve(RunFolder.generationFileName(1));
        Path card = folder.resolve("third.creature");

        Result saved = run("replay", population.toString(), "--index", "3", "--save-card", card.toString(), "--name",
                "Third", "--note", "the fourth of generation 1");
        Result replayed = run("replay", card.toString(), "--headless", "--check");

        assertThat(saved.exitCode()).as(saved.err()).isZero();
        assertThat(replayed.exitCode()).as(replayed.out()).isZero();
        CreatureCard read = CreatureCard.read(card);
        PopulationFile.Entry fourth = PopulationFile.read(population, read.config()).get(3);
        assertThat(read.genome()).isEqualTo(fourth.genome());
        assertThat(read.recordedFitness()).isEqualTo(fourth.recordedFitness());
        assertThat(read.name()).isEqualTo("Third");
        assertThat(read.note()).isEqualTo("the fourth of generation 1");
        assertThat(read.config()).isEqualTo(RunConfig.from(SettingsFile.readRun(runFolder.resolve(RunFolder.SETTINGS))));
    }

    @Test
    void aNameOfTwoLinesOrANameWithoutACardIsRefused() {
        Path card = folder.resolve("x.creature");
        String best = RECORDINGS.resolve("roller").resolve("best.txt").toString();

        Result twoLines = run("replay", best, "--save-card", card.toString(), "--name", "a\nb");
        Result noCard = run("replay", best, "--headless", "--name", "Rita");

        assertThat(twoLines.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(twoLines.err()).contains("--name: a card's name must be one line");
        assertThat(noCard.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(noCard.err()).contains("--name and --note need --save-card");
        assertThat(card).doesNotExist();
    }

    @Test
    void evolveFromACardStartsWithItsGenomeAndItsSettingsTheSeedsPopulationFillingTheRest() throws Exception {
        Path card = cardOf("roller");
        CreatureCard read = CreatureCard.read(card);
        String[] shorter = {"--generations", "1", "--population", "4", "--lifespan", "300", "--threads", "1"};
        Path seeded = folder.resolve("seeded");
        Path plain = folder.resolve("plain");

        Result result = run(GeneticReanimation.args("evolve", shorter, "--from-card", card.toString(), "--out",
                seeded.toString()));
        SmallRuns.evolve(shorter).and("--seed", "11").into(plain);

        assertThat(result.exitCode()).as(result.err()).isZero();
        RunConfig config = RunConfig.from(SettingsFile.readRun(seeded.resolve(RunFolder.SETTINGS)));
        assertThat(config.seed()).as("the card's seed").isEqualTo(read.config().seed());
        assertThat(config.physics()).isEqualTo(read.config().physics());
        assertThat(config.lifespan()).as("an option given wins").isEqualTo(300);
        List<PopulationFile.Entry> first = PopulationFile.read(seeded.resolve(RunFolder.INITIAL_POPULATION), config);
        List<PopulationFile.Entry> random = PopulationFile.read(plain.resolve(RunFolder.generationFileName(0)), config);
        assertThat(first.get(0).genome()).isEqualTo(read.genome());
        for (int i = 1; i < 4; i++) {
            assertThat(first.get(i).genome()).isEqualTo(random.get(i).genome());
        }
        Result resumed = run("evolve", "--resume", seeded.toString());
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
    }

    @Test
    void evolveFromACardRefusesOptionsThatChangeItsGenomeAndASecondStart() throws Exception {
        Path card = cardOf("roller");
        Path out = folder.resolve("never");

        Result body = run("evolve", "--from-card", card.toString(), "--free-nodes", "3", "--out", out.toString());
        Result both = run("evolve", "--from-card", card.toString(), "--from", card.toString(), "--out",
                out.toString());

        assertThat(body.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(body.err().strip()).isEqualTo(card + ": its genome has 25 genes, but the settings given with it"
                + " need 49 (segments=5, inputs=height, free-nodes=3: 7 nodes): options that change the body or the"
                + " brain do not apply to a card");
        assertThat(both.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(both.err()).contains("--from and --from-card both name a start");
        assertThat(out).doesNotExist();
    }
}
