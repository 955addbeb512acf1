package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Real processes racing for one run folder: one writes it, every other is refused and changes nothing. */
class OneWriterTest {
    private static final int WRITERS = 3;
    private static final int ROUNDS = 3;

    @TempDir
    Path temp;

    @Test
    void ofThreeRunsStartedOnOneFolderAtOnceOneWritesItAndTheOthersAreRefused() throws Exception {
        for (int round = 0; round < ROUNDS; round++) {
            Path folder = temp.resolve("race-" + round);
            List<Process> writers = new ArrayList<>();
            for (int s = 1; s <= WRITERS; s++) {
                writers.add(GeneticReanimation.start(temp.resolve("logs-" + round + "-" + s), "evolve", "--seed",
                        Integer.toString(s), "--lifespan", Integer.toString(100 * s), "--generations", "4",
                        "--population", "4", "--threads", "1", "--out", folder.toString()));
            }
            int winner = -1;
            for (int s = 1; s <= WRITERS; s++) {
                int code = writers.get(s - 1).waitFor();
                String err = Files.readString(temp.resolve("logs-" + round + "-" + s).resolve("err.txt"));
                if (code == ExitCode.OK) {
                    assertThat(winner).as("a second writer succeeded in round %d", round).isEqualTo(-1);
                    winner = s;
                } else {
                    // Refused while the winner writes (a failure that ends with it), or after it began (bad input).
                    assertThat(err).hasLineCount(1);
                    if (code == ExitCode.FAILURE) {
                        assertThat(err).contains(folder + ": another process is writing this run; let it finish or"
                                + " stop it first");
                    } else {
                        assertThat(code).as(err).isEqualTo(ExitCode.USAGE);
                        assertThat(err).contains(folder + ": already holds a run");
                    }
                }
            }
            assertThat(winner).as("no writer succeeded in round %d", round).isPositive();
            ResumePoint point = ResumePoint.read(folder);
            assertThat(point.config().seed()).as("the settings are the winner's").isEqualTo(winner);
            assertThat(point.finished()).isTrue();
            GeneticReanimation.Result check = GeneticReanimation.run("replay",
                    folder.resolve(RunFolder.bestFileName(3)).toString(), "--headless", "--check");
            assertThat(check.exitCode()).as(check.out()).isZero();
        }
    }

    @Test
    @SuppressWarnings("try") // the claim is held for its scope
    void readingTheSettingsOfARunBeingWrittenKeepsOtherProcessesOut() throws Exception {
        Path folder = SmallRuns.run(SmallRuns.config(3, 4, 30, 2), temp.resolve("run"));
        Files.delete(folder.resolve(RunFolder.bestFileName(2)));
        try (RunClaim claim = RunClaim.take(folder)) {
            // Under POSIX, closing any handle on a locked file drops the lock: this must not be that file.
            SettingsFile.read(folder.resolve(RunFolder.SETTINGS));
            Process resume = GeneticReanimation.start(temp.resolve("logs"), "evolve", "--resume", folder.toString());
            assertThat(resume.waitFor()).isEqualTo(ExitCode.FAILURE);
            assertThat(Files.readString(temp.resolve("logs").resolve("err.txt"))).isEqualTo("genetic-reanimation evolve: "
                    + "cannot write: " + folder + ": another process is writing this run; let it finish or stop it first\n");
        }
        assertThat(folder.resolve(RunFolder.bestFileName(2))).doesNotExist();
    }
}
