package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assumptions.assumeThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A folder that cannot be made and a disk that fills up: one line naming the file and the
 * problem, exit 1, and every generation written before the trouble stays intact and resumable.
 */
class DiskTroubleTest {
    private static final SmallRuns.Evolve RUN = SmallRuns.evolve("--seed", "9", "--population", "4", "--lifespan", "30",
            "--generations", "100", "--threads", "1");

    @TempDir
    Path temp;


    @Test
    void anOutFolderUnderARegularFileIsOneClearError() throws Exception {
        Path file = Files.writeString(temp.resolve("notes.txt"), "not a folder");
        GeneticReanimation.Result result = GeneticReanimation.run(RUN.args(file.resolve("run")));
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).isEqualTo("genetic-reanimation evolve: " + file.resolve("run")
                + ": cannot create the folder: Not a directory\n");
    }

    @Test
    void anOutFolderThatIsARegularFileIsOneClearError() throws Exception {
        Path file = Files.writeString(temp.resolve("notes.txt"), "not a folder");
        GeneticReanimation.Result result = GeneticReanimation.run(RUN.args(file));
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).isEqualTo("genetic-reanimation evolve: " + file
                + ": exists and is not a folder\n");
    }

    @Test
    void anOutFolderInAFileSystemThatRefusesFoldersIsOneClearError() {
        Path proc = Path.of("/proc");
        assumeThat(Files.isDirectory(proc.resolve("self"))).as("a Linux /proc").isTrue();
        GeneticReanimation.Result result = GeneticReanimation.run(RUN.args(proc.resolve("genetic-reanimation-run")));
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).startsWith("genetic-reanimation evolve: /proc/genetic-reanimation-run: "
                + "cannot create the folder: ").hasLineCount(1);
    }

    /**
     * The file size limit of the shell ({@code ulimit -f}) makes writes fail as a full disk does,
     * with no privileges needed: stats.csv grows each generation until it no longer fits.
     */
    @Test
    void aFullDiskStopsTheRunWithOneErrorAndLeavesEarlierGenerationsToResume() throws Exception {
        Path bash = Path.of("/bin/bash");
        assumeThat(Files.isExecutable(bash)).as("a POSIX shell").isTrue();
        Path folder = Files.createDirectories(temp.resolve("full"));
        Path logs = temp.resolve("logs");
        Files.createDirectories(logs);
        List<String> command = new ArrayList<>(List.of(bash.toString(), "-c", "ulimit -f 4 && exec \"$@\"", "evolve"));
        command.addAll(GeneticReanimation.javaCommand(RUN.args(folder)));
        Process process = new ProcessBuilder(command)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(logs.resolve("err.txt").toFile())
                .start();
        assertThat(process.waitFor()).isEqualTo(ExitCode.FAILURE);

        List<String> stats = Files.readAllLines(folder.resolve(RunFolder.STATS));
        int last = stats.size() - 2;
        assertThat(last).as("generations written before the disk filled").isBetween(10, 90);
        assertThat(Files.readString(logs.resolve("err.txt"))).isEqualTo("genetic-reanimation evolve: cannot write: "
                + folder.resolve(RunFolder.STATS) + ": File too large; generations 0.." + last + " are complete in "
                + folder + "; once it can be written, continue with: genetic-reanimation evolve --resume " + folder + "\n");

        Path uninterrupted = temp.resolve("uninterrupted");
        RUN.into(uninterrupted);
        for (int g = 0; g <= last; g++) {
            for (String name : List.of(RunFolder.generationFileName(g), RunFolder.bestFileName(g))) {
                assertThat(folder.resolve(name)).hasSameBinaryContentAs(uninterrupted.resolve(name));
            }
        }
        assertThat(GeneticReanimation.run("evolve", "--resume", folder.toString()).exitCode()).isZero();
        assertIdentical(folder, uninterrupted);
    }
}
