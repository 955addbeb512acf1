package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;

/**
 * Real {@code evolve} processes stopped the hard way (SIGKILL) and the polite way (SIGTERM, as
 * Ctrl-C), then resumed: the folder must end up byte for byte as an uninterrupted run's.
 */
class CrashAndResumeTest {
    private static final int GENERATIONS = 100;
    private static final SmallRuns.Evolve RUN = SmallRuns.evolve("--seed", "5", "--population", "4", "--lifespan", "60",
            "--mutation-rate", "0.2", "--generations", Integer.toString(GENERATIONS), "--threads", "1");

    @RegisterExtension
    static final SmallRuns.Evolved UNINTERRUPTED = RUN.evolved();

    @TempDir
    Path temp;

    /** Waits until generation {@code g} is written, then kills the process with SIGKILL. */
    private static void killAfter(Process process, Path folder, int g) throws Exception {
        SmallRuns.killAfter(process, folder, g, GENERATIONS);
    }

    @Test
    void aRunKilledTwiceAndResumedTwiceEqualsAnUninterruptedOneByteForByte() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("killed"));
        killAfter(GeneticReanimation.start(temp.resolve("logs-1"), RUN.args(folder)), folder, 15);

        killAfter(GeneticReanimation.start(temp.resolve("logs-2"), "evolve", "--resume", folder.toString(), "--threads", "2"),
                folder, 45);

        GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        assertThat(resumed.out()).startsWith("Resuming " + folder + " at generation ");
        UNINTERRUPTED.assertResumedTo(folder);
    }

    @Test
    void aBristledMuscleWormKilledAndResumedEqualsAnUninterruptedOne() throws Exception {
        assertKilledAndResumedIsUninterrupted(40, 10, "--joint", "muscle", "--setae", "5");
    }

    @Test
    void anEvolvingQuadrupedKilledAndResumedEqualsAnUninterruptedOne() throws Exception {
        assertKilledAndResumedIsUninterrupted(30, 8, "--body", "quadruped", "--evolve-body", "true");
    }

    @Test
    void aRunOnHillsDrawnAnewEachGenerationKilledAndResumedEqualsAnUninterruptedOne() throws Exception {
        assertKilledAndResumedIsUninterrupted(30, 8, "--terrain", "hills", "--terrain-varies", "generation",
                "--lifespan", "400");
    }

    private void assertKilledAndResumedIsUninterrupted(int generations, int killedAfter, String... options)
            throws Exception {
        RUN.and(options).assertKilledAndResumedIsUninterrupted(generations, killedAfter, temp);
    }

    @Test
    void aTerminatedRunStopsCleanlySaysHowToResumeAndResumesToTheSameBytes() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("terminated"));
        Path logs = temp.resolve("logs");
        Process process = GeneticReanimation.start(logs, RUN.args(folder));
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.generationFileName(10), process::isAlive)).isTrue();
        process.destroy();
        assertThat(process.waitFor()).as("exit status after SIGTERM").isEqualTo(128 + 15);

        String out = Files.readString(logs.resolve("out.txt"));
        assertThat(out).containsPattern("Stopped: generations 0\\.\\.\\d+ are complete in " + folder
                + "; continue it with:\n  genetic-reanimation evolve --resume " + folder + "\n$");
        assertThat(Files.readString(logs.resolve("err.txt"))).isEmpty();
        int reached = Integer.parseInt(out.replaceAll("(?s).*Stopped: generations 0\\.\\.(\\d+).*", "$1"));
        assertThat(Files.readAllLines(folder.resolve(RunFolder.STATS))).hasSize(reached + 2);

        assertThat(GeneticReanimation.run("evolve", "--resume", folder.toString()).exitCode()).isZero();
        UNINTERRUPTED.assertResumedTo(folder);
    }

    @Test
    void aRunThatAnotherProcessIsWritingIsNotResumedBesideIt() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("busy"));
        Process process = GeneticReanimation.start(temp.resolve("logs"), RUN.args(folder));
        try {
            assertThat(GeneticReanimation.awaitFile(folder, RunFolder.generationFileName(3), process::isAlive)).isTrue();
            GeneticReanimation.Result second = GeneticReanimation.run("evolve", "--resume", folder.toString());
            assertThat(second.exitCode()).isEqualTo(ExitCode.FAILURE);
            assertThat(second.err()).isEqualTo("genetic-reanimation evolve: cannot write: " + folder
                    + ": another process is writing this run; let it finish or stop it first\n");
        } finally {
            process.destroyForcibly();
            process.waitFor();
        }
        assertThat(GeneticReanimation.run("evolve", "--resume", folder.toString()).exitCode()).isZero();
        UNINTERRUPTED.assertResumedTo(folder);
    }
}
