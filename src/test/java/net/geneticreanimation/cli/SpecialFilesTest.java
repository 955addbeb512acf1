package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.time.Duration;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * FIFOs, links, devices and endless streams as inputs and outputs, all made by the test in its
 * own folder (the system's {@code /dev} is never used): each input is refused at once with one
 * line, or read up to its limit; no output replaces anything but a regular file, nor an input.
 */
class SpecialFilesTest {
    /** Only a guard against a hang: every case here answers at once. */
    private static final Duration HANG = Duration.ofSeconds(60);

    @TempDir
    static Path shared;
    @TempDir
    Path temp;

    private static Path run;

    @BeforeAll
    static void makeARun() {
        run = SmallRuns.run(SmallRuns.config(3, 4, 30, 8), shared.resolve("run"));
    }

    private static Path fifo(Path path) throws IOException, InterruptedException {
        Process mkfifo = new ProcessBuilder("mkfifo", path.toString()).start();
        assertThat(mkfifo.waitFor()).isZero();
        return path;
    }

    private static GeneticReanimation.Result refusedAtOnce(int exitCode, String message, String... args) {
        GeneticReanimation.Result result = assertTimeoutPreemptively(HANG, () -> GeneticReanimation.run(args));
        assertThat(result.exitCode()).as(result.err()).isEqualTo(exitCode);
        assertThat(result.err()).hasLineCount(1).contains(message).doesNotContain("Exception");
        return result;
    }

    private static String best() {
        return run.resolve(RunFolder.bestFileName(2)).toString();
    }

    @Test
    void aFifoAsAnyInputIsRefusedAtOnce() throws Exception {
        Path fifo = fifo(temp.resolve("fifo"));
        String notRegular = fifo + ": is not a regular file";
        refusedAtOnce(Main.USAGE, notRegular, "replay", fifo.toString(), "--headless");
        refusedAtOnce(Main.USAGE, notRegular, "evolve", "--from", fifo.toString(), "--out", temp.resolve("a").toString());
        refusedAtOnce(Main.USAGE, notRegular, "evolve", "--config", fifo.toString(), "--out", temp.resolve("b").toString());
        refusedAtOnce(Main.USAGE, notRegular, "replay", best(), "--headless", "--config", fifo.toString());
    }

    @Test
    void aFifoInARunFolderIsRefusedOnResume() throws Exception {
        for (String name : new String[] {RunFolder.SETTINGS, RunFolder.STATS, RunFolder.generationFileName(2)}) {
            Path copy = net.geneticreanimation.testing.Folders.copy(run, temp.resolve("fifo-" + name));
            Files.delete(copy.resolve(name));
            fifo(copy.resolve(name));
            refusedAtOnce(Main.USAGE, copy.resolve(name) + ": is not a regular file", "evolve", "--resume",
                    copy.toString());
        }
    }

    @Test
    void anEndlessStreamIsReadUpToTheLimitAndRefused() throws Exception {
        Process evolve = GeneticReanimation.start(temp.resolve("logs"), "evolve", "--config", "/dev/stdin",
                "--out", temp.resolve("never").toString());
        byte[] blank = new byte[64 * 1024];
        java.util.Arrays.fill(blank, (byte) '\n');
        try (OutputStream in = evolve.getOutputStream()) {
            while (evolve.isAlive()) {
                in.write(blank);
            }
        } catch (IOException closedByTheReader) {
            // The program stopped reading at its limit and ended: what is expected.
        }
        assertThat(evolve.waitFor()).isEqualTo(Main.USAGE);
        assertThat(Files.readString(temp.resolve("logs").resolve("err.txt"))).isEqualTo(
                "/dev/stdin: is too large for a settings file (more than 1048576 bytes; at most 1048576)\n");
        assertThat(temp.resolve("never")).doesNotExist();
    }

    @Test
    void outputsReplaceNoFifoLinkOrDevice() throws Exception {
        Path fifo = fifo(temp.resolve("trace-fifo"));
        refusedAtOnce(Main.USAGE, "--trace: " + fifo + ": is a special file", "replay", best(), "--headless",
                "--trace", fifo.toString());
        Path target = Files.writeString(temp.resolve("mine.txt"), "mine\n");
        Path link = Files.createSymbolicLink(temp.resolve("link.gif"), target);
        refusedAtOnce(Main.USAGE, "--gif: " + link + ": is a symbolic link", "replay", best(), "--gif", link.toString());
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(target).hasContent("mine");
        assertThat(fifo).satisfies(f -> assertThat(Files.isRegularFile(f, LinkOption.NOFOLLOW_LINKS)).isFalse());

        // A device node of our own (a null device in this test's folder), where the system lets us make one.
        Path device = temp.resolve("mynull");
        if (new ProcessBuilder("mknod", device.toString(), "c", "1", "3").start().waitFor() == 0) {
            refusedAtOnce(Main.USAGE, "--trace: " + device + ": is a special file", "replay", best(), "--headless",
                    "--trace", device.toString());
            assertThat(Files.isRegularFile(device)).isFalse();
        }
    }

    @Test
    void outputsReplaceNeitherTheInputNorAFileOfARun() throws Exception {
        byte[] genome = Files.readAllBytes(Path.of(best()));
        byte[] settings = Files.readAllBytes(run.resolve(RunFolder.SETTINGS));
        refusedAtOnce(Main.USAGE, "is an input of this replay", "replay", best(), "--headless", "--trace", best());
        refusedAtOnce(Main.USAGE, "is an input of this replay", "replay", best(), "--gif",
                run.resolve(RunFolder.SETTINGS).toString());
        refusedAtOnce(Main.USAGE, "is a file of the run in " + run, "replay", best(), "--headless", "--trace",
                run.resolve(RunFolder.bestFileName(1)).toString());
        assertThat(Files.readAllBytes(Path.of(best()))).isEqualTo(genome);
        assertThat(Files.readAllBytes(run.resolve(RunFolder.SETTINGS))).isEqualTo(settings);
    }

    @Test
    void aGifAndATraceAreBothWritten() {
        Path gif = temp.resolve("worm.gif");
        Path trace = temp.resolve("worm.csv");
        GeneticReanimation.Result result = GeneticReanimation.run("replay", best(), "--gif", gif.toString(), "--trace",
                trace.toString(), "--check");
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(gif).isNotEmptyFile();
        assertThat(trace).content().hasLineCount(31);
    }

    @Test
    void settingsBesideTheFileThatAreAFolderAreRefused() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("odd"));
        Files.copy(Path.of(best()), folder.resolve("best.txt"));
        Files.createDirectories(folder.resolve(RunFolder.SETTINGS));
        refusedAtOnce(Main.USAGE, folder.resolve(RunFolder.SETTINGS) + ": is a folder, not a settings file", "replay",
                folder.resolve("best.txt").toString(), "--headless");
    }
}
