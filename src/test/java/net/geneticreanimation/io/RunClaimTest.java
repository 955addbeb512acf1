package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.cli.ExitCode;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A claim holds for as long as it is open, whatever its own process asks of the folder meanwhile. */
class RunClaimTest {
    @TempDir
    Path temp;

    @Test
    void aProcessAskingAboutItsOwnClaimKeepsIt() throws Exception {
        Path run = SmallRuns.run(SmallRuns.config(2, 3, 10, 1), temp.resolve("run"));
        try (RunClaim claim = RunClaim.take(run)) {
            // Each of these used to open the lock file a second time and close it, which drops a
            // POSIX lock held by the same process.
            assertThat(RunClaim.held(run)).isTrue();
            assertThat(RunHistory.read(run).beingWritten()).isTrue();
            Process other = GeneticReanimation.start(temp.resolve("logs"), "evolve", "--resume", run.toString());
            assertThat(other.waitFor()).isEqualTo(ExitCode.FAILURE);
            assertThat(Files.readString(temp.resolve("logs").resolve("err.txt")))
                    .contains(run + ": another process is writing this run");
        }
        assertThat(RunClaim.held(run)).isFalse();
    }
}
