package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import net.geneticreanimation.cli.Main;
import net.geneticreanimation.render.Palette;
import net.geneticreanimation.render.WorldPainter;
import net.geneticreanimation.testing.Folders;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The real window on a real (virtual) X display: the command evolves, replays, screenshots
 * itself once the run is done, and exits 0.
 */
class ViewerWindowTest {
    private static Process launch(VirtualDisplay display, Path log, String... args) throws Exception {
        ProcessBuilder builder = new ProcessBuilder(GeneticReanimation.javaCommand(args)).redirectErrorStream(true)
                .redirectOutput(log.toFile());
        builder.environment().put("DISPLAY", display.name());
        return builder.start();
    }

    @Test
    void theGuiEvolvesReplaysAndSavesAScreenshotOfWorldAndChart(@TempDir Path folder) throws Exception {
        Path screenshot = folder.resolve("window.png");
        Path run = folder.resolve("run");
        Path log = folder.resolve("output.txt");
        int exit;
        try (VirtualDisplay display = VirtualDisplay.open()) {
            Process gui = launch(display, log, "gui", "--seed", "1", "--population", "6", "--generations", "2",
                    "--lifespan", "600", "--screenshot", screenshot.toString(), "--exit-when-done",
                    "--out", run.toString());
            // A bound for a hung window, not a measurement: the run takes a few seconds.
            assertThat(gui.waitFor(5, TimeUnit.MINUTES)).as("the window closed by itself").isTrue();
            exit = gui.exitValue();
        }

        assertThat(exit).as(Files.readString(log, StandardCharsets.UTF_8)).isZero();
        assertThat(Files.readAllLines(run.resolve("stats.csv"))).hasSize(3);
        // Byte for byte the folder evolve writes: GUI and command-line runs are interchangeable.
        Folders.assertIdentical(run, SmallRuns.evolve("--seed", "1", "--population", "6", "--generations", "2",
                "--lifespan", "600").into(folder.resolve("evolved")));
        BufferedImage image = ImageIO.read(screenshot.toFile());
        assertThat(image.getWidth()).isGreaterThan(800);
        int w = image.getWidth();
        int h = image.getHeight();
        // The world view fills the upper part of the right-hand side, the chart the lower.
        Rectangle upper = new Rectangle(w / 4, 0, w * 3 / 4, h * 2 / 5);
        Rectangle lower = new Rectangle(w / 4, h / 2, w * 3 / 4, h / 2 - 60);
        assertThat(Pixels.count(image, upper, WorldPainter.GROUND_FILL, 0)).as("ground").isGreaterThan(5000);
        assertThat(Pixels.count(image, upper, WorldPainter.WORM_OUTLINE, 10)).as("worm").isGreaterThan(40);
        assertThat(Pixels.solidBlocks(image, lower, Palette.MAX, 4)).as("max points").isEqualTo(2);
        assertThat(Pixels.solidBlocks(image, lower, Palette.MEAN, 4)).as("mean points").isEqualTo(2);
        assertThat(Pixels.solidBlocks(image, lower, Palette.MIN, 4)).as("min points").isEqualTo(2);
    }

    @Test
    void withADisplayThatCannotBeReachedTheGuiSaysSoAndExitsOne(@TempDir Path folder) throws Exception {
        Path log = folder.resolve("output.txt");
        ProcessBuilder builder = new ProcessBuilder(GeneticReanimation.javaCommand("gui")).redirectErrorStream(true).redirectOutput(log.toFile());
        // Display 32767 has no server: nobody starts that many.
        builder.environment().put("DISPLAY", ":32767");
        Process gui = builder.start();
        assertThat(gui.waitFor(2, TimeUnit.MINUTES)).isTrue();

        assertThat(gui.exitValue()).isEqualTo(1);
        assertThat(Files.readAllLines(log)).singleElement().asString()
                .startsWith("genetic-reanimation gui: no display to open a window on: ");
    }

    @Test
    void withoutADisplayTheGuiSaysSoAndExitsOne(@TempDir Path folder) throws Exception {
        Path log = folder.resolve("output.txt");
        List<String> command = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"),
                Main.class.getName(), "gui");
        Process gui = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        assertThat(gui.waitFor(2, TimeUnit.MINUTES)).isTrue();

        assertThat(gui.exitValue()).isEqualTo(1);
        assertThat(Files.readAllLines(log)).singleElement().asString().startsWith("genetic-reanimation gui: no display");
    }
}
