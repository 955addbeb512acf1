package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What {@code evolve --resume} says besides evolving. */
class ResumeCommandTest {
    @TempDir
    Path temp;

    @Test
    void resumingAFinishedRunSaysSoAndChangesNothing() throws Exception {
        Path folder = SmallRuns.run(SmallRuns.config(3, 3, 10, 2), temp.resolve("done"));
        String stats = Files.readString(folder.resolve(RunFolder.STATS));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).isZero();
        assertThat(result.out()).contains("The run in " + folder + " is already complete (3 generations).");
        assertThat(Files.readString(folder.resolve(RunFolder.STATS))).isEqualTo(stats);
    }

    @Test
    void aRunBegunByAnotherVersionIsResumedWithANote() throws Exception {
        Path folder = SmallRuns.run(SmallRuns.config(3, 3, 10, 2), temp.resolve("old"));
        Files.delete(folder.resolve(RunFolder.bestFileName(2)));
        Files.delete(folder.resolve(RunFolder.generationFileName(2)));
        Path stats = folder.resolve(RunFolder.STATS);
        Files.writeString(stats, Files.readString(stats).replaceAll("(?m)^2,.*\n", ""));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).isZero();
        assertThat(result.out()).contains("\nNote: version " + SmallRuns.VERSION + " began this run and this is version "
                + Version.current() + ";");
        assertThat(result.out()).contains("Resuming " + folder + " at generation 2 of 3");
    }

    @Test
    void anInterruptedEvolveExitsWith130AndPrintsTheResumeCommand() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("interrupted run"));
        AtomicReference<GeneticReanimation.Result> result = new AtomicReference<>();
        Thread evolve = new Thread(() -> result.set(GeneticReanimation.run("evolve", "--out", folder.toString(),
                "--generations", "500", "--population", "3", "--lifespan", "20", "--threads", "1")));
        evolve.start();
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.generationFileName(2), evolve::isAlive)).isTrue();
        evolve.interrupt();
        evolve.join();

        assertThat(result.get().exitCode()).isEqualTo(Main.INTERRUPTED);
        assertThat(result.get().out()).containsPattern("Stopped: generations 0\\.\\.\\d+ are complete in " + folder
                + "; continue it with:\n  genetic-reanimation evolve --resume '" + folder + "'\n$");
        assertThat(result.get().err()).isEmpty();
    }

    @Test
    void theResumeCommandQuotesAFolderForTheShellOnlyWhenNeeded() {
        assertThat(GenerationReport.shellWord("runs/run-20261214-seed7")).isEqualTo("runs/run-20261214-seed7");
        assertThat(GenerationReport.shellWord("my runs/it's")).isEqualTo("'my runs/it'\\''s'");
    }
}
