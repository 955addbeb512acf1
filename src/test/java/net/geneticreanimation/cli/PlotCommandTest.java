package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import net.geneticreanimation.render.ChartTheme;
import net.geneticreanimation.render.Palette;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PlotCommandTest {
    private static final int GENERATIONS = 3;
    @TempDir
    static Path shared;
    @TempDir
    Path temp;
    private static Path first;
    private static Path second;

    @BeforeAll
    static void twoRuns() {
        first = SmallRuns.run(SmallRuns.config(GENERATIONS, 4, 120, 1), shared.resolve("first"));
        second = SmallRuns.run(SmallRuns.config(GENERATIONS, 4, 120, 2), shared.resolve("second"));
    }

    private static BufferedImage read(Path png) throws Exception {
        assertThat(png).exists();
        return ImageIO.read(png.toFile());
    }

    /** The markers of one panel, without its legend (the bottom 40 px), whose key repeats each marker. */
    private static int maxMarkers(BufferedImage image, int top, int height) {
        return Pixels.solidBlocks(image, new Rectangle(0, top, image.getWidth(), height - 40), Palette.MAX, 4);
    }

    @Test
    void oneRunIsDrawnAtTheSizeAskedWithAMaxMarkerPerGeneration() throws Exception {
        Path png = temp.resolve("one.png");

        var result = GeneticReanimation.run("plot", first.toString(), "--out", png.toString(), "--width", "640",
                "--height", "360");

        assertThat(result.exitCode()).as(result.err()).isZero();
        BufferedImage image = read(png);
        assertThat(image.getWidth()).isEqualTo(640);
        assertThat(image.getHeight()).isEqualTo(360);
        assertThat(maxMarkers(image, 0, 360)).isEqualTo(GENERATIONS);
        assertThat(Pixels.count(image, Palette.MEAN, 0)).as("mean line").isGreaterThan(50);
        assertThat(Pixels.count(image, Palette.MIN, 0)).as("min line").isGreaterThan(50);
    }

    @Test
    void twoRunsGetOnePanelEachOneBelowTheOther() throws Exception {
        Path png = temp.resolve("two.png");

        var result = GeneticReanimation.run("plot", first.toString(), second.toString(), "--out", png.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        BufferedImage image = read(png);
        assertThat(image.getWidth()).isEqualTo(PlotCommand.DEFAULT_WIDTH);
        assertThat(image.getHeight()).isEqualTo(2 * PlotCommand.DEFAULT_PANEL_HEIGHT);
        int panel = PlotCommand.DEFAULT_PANEL_HEIGHT;
        assertThat(maxMarkers(image, 0, panel)).as("upper panel").isEqualTo(GENERATIONS);
        assertThat(maxMarkers(image, panel, panel)).as("lower panel").isEqualTo(GENERATIONS);
    }

    @Test
    void anOverlayDrawsEachRunInItsOwnColour() throws Exception {
        Path png = temp.resolve("overlay.png");

        var result = GeneticReanimation.run("plot", first.toString(), second.toString(), "--overlay", "--out",
                png.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        BufferedImage image = read(png);
        assertThat(image.getHeight()).isEqualTo(PlotCommand.DEFAULT_PANEL_HEIGHT);
        Rectangle plotArea = new Rectangle(0, 0, image.getWidth(), image.getHeight() - 60);
        assertThat(Pixels.count(image, plotArea, Palette.series(0), 0)).as("first run").isGreaterThan(50);
        assertThat(Pixels.count(image, plotArea, Palette.series(1), 0)).as("second run").isGreaterThan(50);
    }

    @Test
    void itDrawsWithNoDisplayAtAll() throws Exception {
        Path png = temp.resolve("headless.png");
        List<String> command = new ArrayList<>(GeneticReanimation.javaCommand("plot", first.toString(), "--out",
                png.toString()));
        command.add(1, "-Djava.awt.headless=true");
        ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true)
                .redirectOutput(temp.resolve("log.txt").toFile());
        builder.environment().remove("DISPLAY");
        builder.environment().remove("WAYLAND_DISPLAY");

        Process process = builder.start();

        assertThat(process.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(process.exitValue()).as(Files.readString(temp.resolve("log.txt"))).isZero();
        assertThat(maxMarkers(read(png), 0, PlotCommand.DEFAULT_PANEL_HEIGHT)).isEqualTo(GENERATIONS);
    }

    @Test
    void aFolderThatIsNotARunIsRefusedInOneLine() throws Exception {
        Path empty = Files.createDirectories(temp.resolve("empty"));

        var result = GeneticReanimation.run("plot", empty.toString(), "--out", temp.resolve("x.png").toString());

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).isEqualTo(empty + ": is not a run folder: it has no run.properties" + System.lineSeparator());
        assertThat(temp.resolve("x.png")).doesNotExist();
    }

    @Test
    void aPictureTooSmallForItsPanelsIsAUsageError() {
        var result = GeneticReanimation.run("plot", first.toString(), second.toString(), "--height", "20", "--out",
                temp.resolve("x.png").toString());

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).contains("--height must be in 32..8000 pixels for 2 panels, was 20");
    }

    @Test
    void aLightChartForPrintCarriesTheTitleGiven() throws Exception {
        Path light = temp.resolve("light.png");
        Path titled = temp.resolve("titled.png");

        var result = GeneticReanimation.run("plot", first.toString(), "--out", light.toString(), "--theme", "light");
        var longer = GeneticReanimation.run("plot", first.toString(), "--out", titled.toString(), "--theme", "light",
                "--title", "Seed 1, a title much longer than the run folder's name");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(longer.exitCode()).as(longer.err()).isZero();
        BufferedImage image = read(light);
        assertThat(image.getRGB(2, 2) & 0xFFFFFF).as("white paper").isEqualTo(0xFFFFFF);
        assertThat(Pixels.solidBlocks(image, new Rectangle(0, 0, image.getWidth(), image.getHeight() - 40),
                ChartTheme.LIGHT.series(Palette.MAX), 4)).as("a max marker per generation, darkened").isEqualTo(GENERATIONS);
        Rectangle titleStrip = new Rectangle(0, 0, image.getWidth(), 24);
        int nameInk = ink(image, titleStrip);
        int titleInk = ink(read(titled), titleStrip);
        assertThat(nameInk).as("the run's name as the default title").isGreaterThan(20);
        assertThat(titleInk).as("the longer title given").isGreaterThan(2 * nameInk);
    }

    @Test
    void anUnknownThemeIsOneLineAndExitTwo() {
        var result = GeneticReanimation.run("plot", first.toString(), "--out", temp.resolve("x.png").toString(),
                "--theme", "sepia");
        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err()).contains("--theme must be dark or light, was 'sepia'");
        assertThat(temp.resolve("x.png")).doesNotExist();
    }

    /** Pixels of {@code area} far from white: the ink of text on light paper. */
    private static int ink(BufferedImage image, Rectangle area) {
        int count = 0;
        for (int y = area.y; y < area.y + area.height; y++) {
            for (int x = area.x; x < area.x + area.width; x++) {
                int rgb = image.getRGB(x, y);
                if (((rgb >> 16) & 0xFF) + ((rgb >> 8) & 0xFF) + (rgb & 0xFF) < 3 * 140) {
                    count++;
                }
            }
        }
        return count;
    }
}
