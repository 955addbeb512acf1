package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Runs with a body and brain other than the original's keep every guarantee a default run
 * has: the same bytes for any thread count, a replay that reproduces the recorded fitness, and
 * a resume after a kill that ends in the bytes of an uninterrupted run.
 */
class BodySettingsRunTest {
    private static final int GENERATIONS = 40;
    /** Seven segments, every input kind, a sine of 30 steps, two free nodes: 20 nodes, 400 weights. */
    private static final SmallRuns.Evolve SEVEN_SEGMENTS = SmallRuns.evolve("--seed", "11", "--population", "4",
            "--lifespan", "80", "--mutation-rate", "0.2", "--generations", Integer.toString(GENERATIONS), "--segments",
            "7", "--inputs", "sine,contact,height,heading,angles", "--sine-period", "30", "--free-nodes", "2");

    @TempDir
    static Path shared;
    @TempDir
    Path temp;

    private static Path oneThread;

    @BeforeAll
    static void runOnOneThread() {
        oneThread = SEVEN_SEGMENTS.and("--threads", "1").into(shared.resolve("one-thread"));
    }

    @Test
    void theRunRecordsItsBodyAndBrainAndGenomesOfTheirLength() throws Exception {
        assertThat(Files.readAllLines(oneThread.resolve(RunFolder.SETTINGS))).contains("segments=7",
                "inputs=sine,contact,height,heading,angles", "sine-period=30", "free-nodes=2");
        // Inputs 1 + 7 + 6 + 2 + 6 = 22 > 6 joints, plus 2 free nodes: 24 nodes.
        assertThat(Files.readAllLines(oneThread.resolve("best-0.txt")).get(4)).isEqualTo(Integer.toString(24 * 24));
        List<String> stats = Files.readAllLines(oneThread.resolve(RunFolder.STATS));
        assertThat(stats.subList(1, stats.size())).as("failed simulations").allMatch(line -> line.endsWith(",0"));
    }

    @Test
    void twoThreadsWriteTheSameBytesAsOne() {
        Path twoThreads = temp.resolve("two-threads");
        SEVEN_SEGMENTS.and("--threads", "2").into(twoThreads);
        assertIdentical(twoThreads, oneThread);
    }

    @Test
    void theBestReplaysToItsRecordedFitness() {
        Result replay = run("replay", oneThread.resolve(RunFolder.bestFileName(GENERATIONS - 1)).toString(),
                "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void aKilledRunResumesToTheBytesOfAnUninterruptedOne() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("killed"));
        Process process = GeneticReanimation.start(temp.resolve("logs"), SEVEN_SEGMENTS.and("--threads", "2").args(folder));
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.generationFileName(5), process::isAlive))
                .as("generation 5 written before the process ended").isTrue();
        process.destroyForcibly();
        assertThat(process.waitFor()).isEqualTo(128 + 9);
        assertThat(folder.resolve(RunFolder.bestFileName(GENERATIONS - 1))).as("killed before the end").doesNotExist();

        Result resumed = run("evolve", "--resume", folder.toString(), "--threads", "1");
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        assertIdentical(folder, oneThread);
    }
}
