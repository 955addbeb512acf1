package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.Golden;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Pins what the model computes, as golden files under src/test/resources/golden/: a change of
 * these bytes is a change of the model, which must be a deliberate, versioned one (old run
 * folders and {@code recordings/} keep replaying exactly). run.properties is not pinned by its bytes, since new settings may add keys to it;
 * instead an old run.properties without them must still load and replay exactly.
 */
class ModelPinTest {
    /** The files of a run that the model decides (run.properties and run.lock are not among them). */
    private static final List<String> PINNED = List.of("generation-0.txt", "generation-1.txt", "generation-2.txt",
            "best-0.txt", "best-1.txt", "best-2.txt", "stats.csv");
    /** {@code evolve --seed 7 --generations 3 --joint servo --model 1}: the model as it was before the joint setting. */
    private static final String SERVO_SEED_7 = "evolve-seed7-servo-model1";
    /** {@code evolve --seed 7 --generations 3 --model 1}: model 1's default, with the original's joint, as it was before model 2. */
    private static final String ORIGINAL_SEED_7 = "evolve-seed7-model1";
    /**
     * {@code evolve --seed 7 --generations 3}: the built-in defaults, pinned under model 2; model 3, the default
     * since, differs from model 2 in task jump only, so its default run gives these bytes too.
     */
    private static final String MODEL_2_SEED_7 = "evolve-seed7";

    private static final String FIXTURES = "/net/geneticreanimation/model/";

    private static void copyFixture(String name, Path to) throws IOException {
        try (InputStream in = ModelPinTest.class.getResourceAsStream(FIXTURES + name)) {
            assertThat(in).as(name).isNotNull();
            Files.copy(in, to);
        }
    }

    @Test
    void theServoJointGivesThePinnedBytes(@TempDir Path dir) throws IOException {
        Path run = SmallRuns.evolve("--seed", "7", "--generations", "3", "--joint", "servo", "--model", "1")
                .into(dir.resolve("run"));

        Golden.assertMatches(run, SERVO_SEED_7, PINNED);
    }

    @Test
    void modelOnesDefaultGivesItsPinnedBytes(@TempDir Path dir) throws IOException {
        Path run = SmallRuns.evolve("--seed", "7", "--generations", "3", "--model", "1").into(dir.resolve("run"));

        assertThat(Files.readString(run.resolve("run.properties"))).contains("\nmodel=1\n").contains("\njoint=original\n");
        Golden.assertMatches(run, ORIGINAL_SEED_7, PINNED);
    }

    @Test
    void modelTwosDefaultGivesItsPinnedBytes(@TempDir Path dir) throws IOException {
        Path run = SmallRuns.evolve("--seed", "7", "--generations", "3", "--model", "2").into(dir.resolve("run"));

        assertThat(Files.readString(run.resolve("run.properties"))).contains("\nmodel=2\n").contains("\njoint=original\n");
        Golden.assertMatches(run, MODEL_2_SEED_7, PINNED);
    }

    @Test
    void theBuiltInDefaultsAreModelThreeAndGiveModelTwosPinnedBytes(@TempDir Path dir) throws IOException {
        Path run = SmallRuns.evolve("--seed", "7", "--generations", "3").into(dir.resolve("run"));

        assertThat(Files.readString(run.resolve("run.properties"))).contains("\nmodel=3\n").contains("\njoint=original\n")
                .contains("\ntask=distance\n");
        Golden.assertMatches(run, MODEL_2_SEED_7, PINNED);
    }

    @Test
    void aModelOneRunCutShortResumesAsModelOne(@TempDir Path dir) throws IOException {
        Path run = SmallRuns.evolve("--seed", "7", "--generations", "3", "--model", "1").into(dir.resolve("run"));
        Files.delete(run.resolve("generation-2.txt"));
        Files.delete(run.resolve("best-2.txt"));
        List<String> stats = Files.readAllLines(run.resolve("stats.csv"));
        Files.write(run.resolve("stats.csv"), stats.subList(0, stats.size() - 1));

        Result resumed = run("evolve", "--resume", run.toString());

        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        Golden.assertMatches(run, ORIGINAL_SEED_7, PINNED);
    }

    @Test
    void anOldRunPropertiesStillLoadsAndReplaysExactly(@TempDir Path dir) throws IOException {
        copyFixture("servo-seed7-run.properties", dir.resolve("run.properties"));
        Files.writeString(dir.resolve("best-2.txt"), Golden.text(SERVO_SEED_7 + "/best-2.txt"), StandardCharsets.ISO_8859_1);

        Result result = run("replay", dir.resolve("best-2.txt").toString(), "--headless", "--check");

        assertThat(result.exitCode()).as(result.out() + result.err()).isZero();
        assertThat(result.out()).contains("exact match");
    }

    @Test
    void anOldRunPropertiesWithoutAJointMeansTheServoItRanWith(@TempDir Path dir) throws Exception {
        Path settings = dir.resolve("run.properties");
        copyFixture("servo-seed7-run.properties", settings);
        assertThat(Files.readString(settings)).doesNotContain("joint");

        RunConfig config = RunConfig.from(SettingsFile.readRun(settings));

        assertThat(config.physics().joint()).isEqualTo(JointKind.SERVO);
    }

    @Test
    void everyShippedRecordingReplaysExactly() throws IOException {
        List<Path> recordings = new ArrayList<>();
        try (DirectoryStream<Path> folders = Files.newDirectoryStream(Path.of("recordings"), Files::isDirectory)) {
            folders.forEach(folder -> recordings.add(folder.resolve("best.txt")));
        }
        assertThat(recordings).isNotEmpty();
        for (Path best : recordings) {
            Result result = run("replay", best.toString(), "--headless", "--check");

            assertThat(result.exitCode()).as(best + ": " + result.out() + result.err()).isZero();
            assertThat(result.out()).as(best.toString()).contains("exact match");
        }
    }
}
