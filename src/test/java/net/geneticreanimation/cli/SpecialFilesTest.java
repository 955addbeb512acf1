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
        refusedAtOnce(ExitCode.USAGE, notRegular, "replay", fifo.toString(), "--headless");
        refusedAtOnce(ExitCode.USAGE, notRegular, "evolve", "--from", fifo.toString(), "--out", temp.resolve("a").toString());
        refusedAtOnce(ExitCode.USAGE, notRegular, "evolve", "--config", fifo.toString(), "--out", temp.resolve("b").toString());
        refusedAtOnce(ExitCode.USAGE, notRegular, "replay", best(), "--headless", "--config", fifo.toString());
        Path card = fifo(temp.resolve("fifo.creature"));
        String cardNotRegular = card + ": is not a regular file";
        refusedAtOnce(ExitCode.USAGE, cardNotRegular, "replay", card.toString(), "--headless");
        refusedAtOnce(ExitCode.USAGE, cardNotRegular, "evolve", "--from-card", card.toString(), "--out",
                temp.resolve("c").toString());
    }

    @Test
    void aFifoInARunFolderIsRefusedOnResume() throws Exception {
        for (String name : new String[] {RunFolder.SETTINGS, RunFolder.STATS, RunFolder.generationFileName(2)}) {
            Path copy = net.geneticreanimation.testing.Folders.copy(run, temp.resolve("fifo-" + name));
            Files.delete(copy.resolve(name));
            fifo(copy.resolve(name));
            refusedAtOnce(ExitCode.USAGE, copy.resolve(name) + ": is not a regular file", "evolve", "--resume",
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
        assertThat(evolve.waitFor()).isEqualTo(ExitCode.USAGE);
        assertThat(Files.readString(temp.resolve("logs").resolve("err.txt"))).isEqualTo(
                "/dev/stdin: is too large for a settings file (more than 1048576 bytes; at most 1048576)\n");
        assertThat(temp.resolve("never")).doesNotExist();
    }

    @Test
    void outputsReplaceNoFifoLinkOrDevice() throws Exception {
        Path fifo = fifo(temp.resolve("trace-fifo"));
        refusedAtOnce(ExitCode.USAGE, "--trace: " + fifo + ": is a special file", "replay", best(), "--headless",
                "--trace", fifo.toString());
        Path target = Files.writeString(temp.resolve("mine.txt"), "mine\n");
        Path link = Files.createSymbolicLink(temp.resolve("link.gif"), target);
        refusedAtOnce(ExitCode.USAGE, "--gif: " + link + ": is a symbolic link", "replay", best(), "--gif", link.toString());
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(target).hasContent("mine");
        assertThat(fifo).satisfies(f -> assertThat(Files.isRegularFile(f, LinkOption.NOFOLLOW_LINKS)).isFalse());

        // A device node of our own (a null device in this test's folder), where the system lets us make one.
        Path device = temp.resolve("mynull");
        if (new ProcessBuilder("mknod", device.toString(), "c", "1", "3").start().waitFor() == 0) {
            refusedAtOnce(ExitCode.USAGE, "--trace: " + device + ": is a special file", "replay", best(), "--headless",
                    "--trace", device.toString());
            assertThat(Files.isRegularFile(device)).isFalse();
        }
    }

    @Test
    void outputsReplaceNeitherTheInputNorAFileOfARun() throws Exception {
        byte[] genome = Files.readAllBytes(Path.of(best()));
        byte[] settings = Files.readAllBytes(run.resolve(RunFolder.SETTINGS));
        Path worm = Files.copy(Path.of(best()), temp.resolve("worm.txt"));
        Path config = Files.writeString(temp.resolve("mine.properties"), "lifespan=30\n");
        refusedAtOnce(ExitCode.USAGE, "is also an input of this command", "replay", worm.toString(), "--headless",
                "--trace", worm.toString());
        refusedAtOnce(ExitCode.USAGE, "is also an input of this command", "replay", worm.toString(), "--config",
                config.toString(), "--gif", config.toString());
        refusedAtOnce(ExitCode.USAGE, "is in the run folder " + run, "replay", best(), "--headless", "--trace", best());
        refusedAtOnce(ExitCode.USAGE, "is in the run folder " + run, "replay", best(), "--gif",
                run.resolve(RunFolder.SETTINGS).toString());
        refusedAtOnce(ExitCode.USAGE, "is in the run folder " + run, "replay", best(), "--headless", "--trace",
                run.resolve(RunFolder.bestFileName(1)).toString());
        assertThat(Files.readAllBytes(Path.of(best()))).isEqualTo(genome);
        assertThat(Files.readAllBytes(run.resolve(RunFolder.SETTINGS))).isEqualTo(settings);
        assertThat(Files.readAllBytes(worm)).isEqualTo(genome);
        assertThat(config).hasContent("lifespan=30");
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
        refusedAtOnce(ExitCode.USAGE, folder.resolve(RunFolder.SETTINGS) + ": is a folder, not a settings file", "replay",
                folder.resolve("best.txt").toString(), "--headless");
    }

    /** Every file of {@code folder}, by name, with its bytes: to show that a refused command changed none. */
    private static java.util.Map<String, byte[]> contents(Path folder) throws IOException {
        java.util.Map<String, byte[]> contents = new java.util.TreeMap<>();
        for (String name : net.geneticreanimation.run.Soak.names(folder)) {
            contents.put(name, Files.readAllBytes(folder.resolve(name)));
        }
        return contents;
    }

    private static void assertUnchanged(Path folder, java.util.Map<String, byte[]> before) throws IOException {
        java.util.Map<String, byte[]> after = contents(folder);
        assertThat(after.keySet()).isEqualTo(before.keySet());
        before.forEach((name, bytes) -> assertThat(after.get(name)).as(name).isEqualTo(bytes));
    }

    @Test
    void plotOutReplacesNoFileOfARunFolderItsOwnOrAnothers() throws Exception {
        Path mine = net.geneticreanimation.testing.Folders.copy(run, temp.resolve("mine"));
        Path other = net.geneticreanimation.testing.Folders.copy(run, temp.resolve("other"));
        var mineBefore = contents(mine);
        var otherBefore = contents(other);
        for (String name : new String[] {RunFolder.STATS, RunFolder.SETTINGS, RunFolder.bestFileName(1),
                RunFolder.generationFileName(2), RunFolder.LOCK, "chart.png"}) {
            refusedAtOnce(ExitCode.USAGE, "is in the run folder " + mine, "plot", mine.toString(), "--out",
                    mine.resolve(name).toString());
            refusedAtOnce(ExitCode.USAGE, "is in the run folder " + other, "plot", mine.toString(), "--out",
                    other.resolve(name).toString());
        }
        assertUnchanged(mine, mineBefore);
        assertUnchanged(other, otherBefore);
        GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", mine.toString());
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
    }

    @Test
    void replayAllCsvReplacesNeitherAnInputNorAFileOfARun() throws Exception {
        Path mine = net.geneticreanimation.testing.Folders.copy(run, temp.resolve("mine"));
        Path config = Files.writeString(temp.resolve("mine.properties"), "lifespan=30\n");
        Path second = Files.copy(mine.resolve(RunFolder.generationFileName(1)), temp.resolve("second.txt"));
        var before = contents(mine);
        String first = Files.copy(mine.resolve(RunFolder.generationFileName(2)), temp.resolve("first.txt")).toString();
        for (Path csv : new Path[] {Path.of(first), second, config}) {
            refusedAtOnce(ExitCode.USAGE, "--csv: " + csv + " is also an input of this command", "replay", first,
                    second.toString(), "--headless", "--all", "--config", config.toString(), "--csv", csv.toString());
        }
        for (String name : new String[] {RunFolder.generationFileName(2), RunFolder.STATS, RunFolder.SETTINGS,
                RunFolder.bestFileName(0), RunFolder.LOCK, "motions.csv"}) {
            refusedAtOnce(ExitCode.USAGE, "is in the run folder " + mine, "replay", second.toString(),
                    mine.resolve(RunFolder.generationFileName(2)).toString(), "--headless", "--all", "--csv",
                    mine.resolve(name).toString());
        }
        assertUnchanged(mine, before);
        assertThat(second).hasSameBinaryContentAs(run.resolve(RunFolder.generationFileName(1)));
        assertThat(config).hasContent("lifespan=30");
    }

    @Test
    void aFifoAsAnExperimentFileIsRefusedAtOnce() throws Exception {
        Path fifo = fifo(temp.resolve("experiment-fifo"));
        refusedAtOnce(ExitCode.USAGE, fifo + ": is not a regular file", "experiment", fifo.toString(), "--out",
                temp.resolve("x").toString(), "--tasks");
    }

    @Test
    void anEndlessStreamOrADeviceAsAnExperimentFileStopsAtItsLimit() throws Exception {
        Process experiment = GeneticReanimation.start(temp.resolve("logs"), "experiment", "/dev/stdin", "--out",
                temp.resolve("x").toString(), "--tasks");
        byte[] comments = new byte[64 * 1024];
        for (int i = 0; i < comments.length; i += 2) {
            comments[i] = '#';
            comments[i + 1] = '\n';
        }
        try (OutputStream in = experiment.getOutputStream()) {
            while (experiment.isAlive()) {
                in.write(comments);
            }
        } catch (IOException closedByTheReader) {
            // The program stopped reading at its limit and ended: what is expected.
        }
        assertThat(experiment.waitFor()).isEqualTo(ExitCode.USAGE);
        assertThat(Files.readString(temp.resolve("logs").resolve("err.txt"))).isEqualTo(
                "/dev/stdin: is too large for an experiment file (more than 1048576 bytes; at most 1048576)\n");
        // A zero device of our own, where the system lets us make one.
        Path zero = temp.resolve("myzero");
        if (new ProcessBuilder("mknod", zero.toString(), "c", "1", "5").start().waitFor() == 0) {
            refusedAtOnce(ExitCode.USAGE, zero + ": is not a regular file", "experiment", zero.toString(), "--out",
                    temp.resolve("x").toString(), "--tasks");
        }
    }

    @Test
    void outputNamesUpTo255BytesAreWritten() throws Exception {
        String longName = "t".repeat(251) + ".csv";
        Path trace = temp.resolve(longName);
        GeneticReanimation.Result traced = GeneticReanimation.run("replay", best(), "--headless", "--trace",
                trace.toString());
        assertThat(traced.exitCode()).as(traced.err()).isZero();
        assertThat(trace).content().hasLineCount(31);
        Path png = temp.resolve("\u00e9".repeat(125) + ".png"); // 250 bytes in UTF-8
        GeneticReanimation.Result plotted = GeneticReanimation.run("plot", run.toString(), "--out", png.toString());
        assertThat(plotted.exitCode()).as(plotted.err()).isZero();
        assertThat(png).isNotEmptyFile();
        try (var files = Files.list(temp)) {
            assertThat(files.map(f -> f.getFileName().toString())).noneMatch(name -> name.endsWith(".tmp"));
        }
    }

    @Test
    void everyRefusedOutputExitsTwoWhateverMakesItBad() throws Exception {
        Path missing = temp.resolve("no-such-folder").resolve("trace.csv");
        refusedAtOnce(ExitCode.USAGE, "--trace: " + missing + ": its folder " + missing.getParent() + " does not exist",
                "replay", best(), "--headless", "--trace", missing.toString());
        Path file = Files.writeString(temp.resolve("notes.txt"), "mine\n");
        refusedAtOnce(ExitCode.USAGE, "--gif: " + file.resolve("x.gif") + ": " + file + " is not a folder", "replay", best(),
                "--gif", file.resolve("x.gif").toString());
        refusedAtOnce(ExitCode.USAGE, "--out: " + temp + ": is a folder", "plot", run.toString(), "--out", temp.toString());
        refusedAtOnce(ExitCode.USAGE, file.resolve("run") + ": cannot create the folder: Not a directory", "evolve",
                "--out", file.resolve("run").toString());
        Path locked = Files.createDirectories(temp.resolve("locked"));
        locked.toFile().setWritable(false);
        try {
            if (!Files.isWritable(locked)) { // as root every folder is writable: nothing to see there
                refusedAtOnce(ExitCode.USAGE, "cannot write into " + locked + ": permission denied", "replay", best(),
                        "--headless", "--trace", locked.resolve("t.csv").toString());
            }
        } finally {
            locked.toFile().setWritable(true);
        }
        assertThat(file).hasContent("mine");
    }
}
