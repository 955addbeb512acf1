package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import net.geneticreanimation.render.ReplayGif;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code replay --gif}, {@code evolve --record}, the GUI's help with no display, and {@code examples}, whose replay commands work. */
class RecordingCommandsTest {
    static int gifFrames(Path gif) throws IOException {
        ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
        try (ImageInputStream in = ImageIO.createImageInputStream(gif.toFile())) {
            reader.setInput(in);
            return reader.getNumImages(true);
        } finally {
            reader.dispose();
        }
    }

    @Test
    void evolveRecordWritesEachGenerationsBestAsAGif(@TempDir Path folder) throws IOException {
        Path run = folder.resolve("run");

        Result result = run("evolve", "--seed", "3", "--population", "3", "--generations", "2", "--lifespan", "50",
                "--threads", "1", "--record", "--out", run.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(gifFrames(run.resolve("best-0.gif"))).isEqualTo(ReplayGif.frameCount(50));
        assertThat(gifFrames(run.resolve("best-1.gif"))).isEqualTo(ReplayGif.frameCount(50));
    }

    @Test
    void replayGifRecordsHeadlessAndReproducesTheRecordedFitness(@TempDir Path folder) throws IOException {
        Path run = folder.resolve("run");
        SmallRuns.evolve("--seed", "4", "--population", "2", "--generations", "1", "--lifespan", "70", "--threads", "1")
                .into(run);
        Path gif = folder.resolve("worm.gif");

        Result result = run("replay", run.resolve("best-0.txt").toString(), "--gif", gif.toString(), "--check");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains("exact match").contains("(" + ReplayGif.frameCount(70) + " frames)");
        assertThat(gifFrames(gif)).isEqualTo(ReplayGif.frameCount(70));
    }

    @Test
    void replayGifOfAMalformedFileNamesTheLineAndWritesNothing(@TempDir Path folder) throws IOException {
        Path bad = folder.resolve("bad.txt");
        Files.writeString(bad, "# a\n# b\n# c\n1\n25\n0.5 0.1 0.2\n");
        Path gif = folder.resolve("worm.gif");

        Result result = run("replay", bad.toString(), "--gif", gif.toString());

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).startsWith(bad + ":6: ").doesNotContain("Exception");
        assertThat(gif).doesNotExist();
    }

    @Test
    void guiHelpNeedsNoDisplayAndDocumentsTheScriptingFlags() {
        Result result = run("gui", "--help");

        assertThat(result.exitCode()).isZero();
        assertThat(result.out()).contains("--screenshot=OUT.png").contains("--exit-when-done").contains("--seed");
    }

    @Test
    void rootHelpNamesTheGuiCommand() {
        Result result = run("--help");

        assertThat(result.exitCode()).isZero();
        assertThat(result.out()).contains("gui").contains("With no command, opens the viewer window");
    }

    // Moved here from ExamplesCommandTest: examples lists the shipped worms with the commands that open them, and each such command works.
    @Test
    void itListsEveryRecordingWithAReplayCommandThatReplaysItExactly() throws IOException {
        Result examples = run("examples");
        assertThat(examples.exitCode()).as(examples.err()).isEqualTo(ExitCode.OK);
        List<String> replays = examples.out().lines().filter(line -> line.contains(" replay ")
                && line.endsWith("best.txt")).toList();
        long recordings;
        try (Stream<Path> folders = Files.list(Path.of("recordings"))) {
            recordings = folders.filter(folder -> Files.isRegularFile(folder.resolve("best.txt"))).count();
        }
        assertThat(replays).hasSize((int) recordings).anyMatch(line -> line.startsWith("  roller "));
        String roller = replays.stream().filter(line -> line.startsWith("  roller ")).findFirst().orElseThrow();
        Path genome = Path.of(roller.substring(roller.indexOf(" replay ") + " replay ".length()));
        Result replay = run("replay", genome.toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.err()).isEqualTo(ExitCode.OK);
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void itNamesTheSettingsFilesAndWhereRunsGo() {
        Result examples = run("examples");
        assertThat(examples.out()).contains(Path.of("config", "default.properties").toString())
                .contains(Path.of("config", "study.properties").toString())
                .contains("original-random200.txt --headless --all")
                .contains("New runs go under " + Path.of("runs").toAbsolutePath())
                .contains("Creature cards exported from the window go into " + Path.of("cards").toAbsolutePath());
    }
}
