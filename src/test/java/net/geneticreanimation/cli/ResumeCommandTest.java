package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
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
}
