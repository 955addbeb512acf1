package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import net.geneticreanimation.render.ReplayGif;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code replay --gif}, {@code evolve --record} and the GUI's help, with no display. */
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

        assertThat(result.exitCode()).isEqualTo(Main.USAGE);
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
}
