package net.geneticreanimation.gui;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static net.geneticreanimation.testing.Folders.copy;
import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.render.Palette;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code gui --resume}: the real window, in a real process on a real (virtual) X display,
 * continues a run cut short as a crash leaves it, to the bytes of the run that never stopped,
 * and shows the whole history in its chart. A folder it must not continue is refused before
 * any window opens (bad input, exit 2) or, when another process writes it, before anything
 * changes (exit 1).
 */
class ResumeWindowTest {
    private static final int GENERATIONS = 3;

    /** A complete run of 3 generations of 6 worms with a short life span. */
    @RegisterExtension
    static final SmallRuns.Evolved COMPLETE = SmallRuns.evolve("--seed", "5", "--population", "6",
            "--generations", Integer.toString(GENERATIONS), "--lifespan", "300", "--threads", "2").evolved();

    @TempDir
    Path temp;

    /** The complete run as a crash during its last generation leaves it: that generation's files and stats line gone. */
    private Path cutShort(String name) {
        return COMPLETE.stoppedAfter(GENERATIONS - 2, temp.resolve(name));
    }

    /** Runs the command in a process of its own on {@code display}, waits for it and returns its exit code. */
    private int runOn(VirtualDisplay display, Path log, String... args) throws Exception {
        ProcessBuilder builder = new ProcessBuilder(GeneticReanimation.javaCommand(args))
                .redirectErrorStream(true).redirectOutput(log.toFile());
        builder.environment().put("DISPLAY", display.name());
        Process gui = builder.start();
        // A bound for a hung window, not a measurement: each run takes a few seconds.
        assertThat(gui.waitFor(5, TimeUnit.MINUTES)).as("the window closed by itself").isTrue();
        return gui.exitValue();
    }

    @Test
    void theWindowContinuesARunCutShortToTheBytesOfTheCompleteRunAndChartsItsWholeHistory() throws Exception {
        Path folder = cutShort("cut-short");
        Path screenshot = temp.resolve("resumed.png");
        Path log = temp.resolve("output.txt");
        int exit;
        try (VirtualDisplay display = VirtualDisplay.open()) {
            exit = runOn(display, log, "gui", "--resume", folder.toString(), "--threads", "1",
                    "--exit-when-done", "--screenshot", screenshot.toString());
        }

        assertThat(exit).as(Files.readString(log, StandardCharsets.UTF_8)).isZero();
        COMPLETE.assertResumedTo(folder);
        BufferedImage image = ImageIO.read(screenshot.toFile());
        int w = image.getWidth();
        int h = image.getHeight();
        // The chart fills the lower part of the right-hand side: the two generations read from
        // the folder and the one evolved after them.
        Rectangle lower = new Rectangle(w / 4, h / 2, w * 3 / 4, h / 2 - 60);
        assertThat(Pixels.solidBlocks(image, lower, Palette.MAX, 4)).as("max points").isEqualTo(GENERATIONS);
        assertThat(Pixels.solidBlocks(image, lower, Palette.MEAN, 4)).as("mean points").isEqualTo(GENERATIONS);
        assertThat(Pixels.solidBlocks(image, lower, Palette.MIN, 4)).as("min points").isEqualTo(GENERATIONS);
    }

    @Test
    void aRunThatAnotherProcessWritesIsLeftAloneWithOneLineAndExitOne() throws Exception {
        Path folder = cutShort("busy");
        Path log = temp.resolve("output.txt");
        Path screenshot = temp.resolve("never.png");
        RunFolder runFolder = ResumePoint.read(folder).folder();
        int exit;
        try (VirtualDisplay display = VirtualDisplay.open(); RunClaim claim = RunClaim.take(runFolder)) {
            exit = runOn(display, log, "gui", "--resume", folder.toString(), "--exit-when-done",
                    "--screenshot", screenshot.toString());
        }

        assertThat(exit).isEqualTo(1);
        assertThat(Files.readAllLines(log)).singleElement().asString().isEqualTo("genetic-reanimation gui: " + folder
                + ": another process is writing this run; let it finish or stop it first");
        assertThat(screenshot).doesNotExist();
        assertThat(folder.resolve(RunFolder.generationFileName(GENERATIONS - 1))).doesNotExist();
    }

    @Test
    void aFolderThatIsNotARunIsRefusedInOneLineWithExitTwo() throws IOException {
        Path folder = Files.createDirectory(temp.resolve("not-a-run"));

        GeneticReanimation.Result result = GeneticReanimation.run("gui", "--resume", folder.toString(),
                "--exit-when-done");

        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().lines()).singleElement().isEqualTo(folder + ": is not a run folder: it has no "
                + RunFolder.SETTINGS);
        assertThat(result.out()).isEmpty();
    }

    @Test
    void anEarlierGenerationFileThatContradictsStatsIsRefusedWithItsLine() throws IOException {
        Path folder = cutShort("tampered");
        Path stats = folder.resolve(RunFolder.STATS);
        List<String> lines = Files.readAllLines(stats, StandardCharsets.ISO_8859_1);
        // Generation 0's line is not the one the resume point checks, only the window's history reads it.
        String[] fields = lines.get(1).split(",");
        fields[3] = "12345.0";
        lines.set(1, String.join(",", fields));
        Files.writeString(stats, String.join("\n", lines) + "\n", StandardCharsets.ISO_8859_1);
        Path before = copy(folder, temp.resolve("before"));

        GeneticReanimation.Result result = GeneticReanimation.run("gui", "--resume", folder.toString());

        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().lines()).singleElement().asString()
                .startsWith(stats + ":2: does not match " + RunFolder.generationFileName(0) + ", which gives '0,");
        assertIdentical(folder, before);
    }

    @Test
    void aMissingEarlierGenerationFileIsRefused() throws IOException {
        Path folder = cutShort("missing");
        Path first = folder.resolve(RunFolder.generationFileName(0));
        Files.delete(first);

        GeneticReanimation.Result result = GeneticReanimation.run("gui", "--resume", folder.toString());

        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().lines()).singleElement().isEqualTo(first + ": no such file");
    }

    @Test
    void settingsOptionsCannotBeCombinedWithResume() throws IOException {
        Path folder = cutShort("with-options");

        GeneticReanimation.Result result = GeneticReanimation.run("gui", "--resume", folder.toString(),
                "--seed", "9", "--config", "other.properties", "--out", "elsewhere");

        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().lines()).singleElement().asString().startsWith("genetic-reanimation gui: --resume "
                + "continues with the run's own settings and folder; it cannot be combined with --seed, --config, --out");
    }

    @Test
    void aCompleteRunHasNothingToResumeAndOpensNoWindow() {
        GeneticReanimation.Result result = GeneticReanimation.run("gui", "--resume", COMPLETE.folder().toString(),
                "--exit-when-done");

        assertThat(result.exitCode()).isZero();
        assertThat(result.out().lines()).singleElement().asString().startsWith("genetic-reanimation gui: the run in "
                + COMPLETE.folder() + " is already complete (3 generations); there is nothing to continue; to look at it,"
                + " open it with: ").endsWith(" gui " + COMPLETE.folder());
        assertThat(result.err()).isEmpty();
    }
}
