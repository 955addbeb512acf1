package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;

/** {@code evolve --record} stopped in every way still ends, once resumed, with every GIF. */
class RecordedRunTest {
    private static final int GENERATIONS = 30;
    private static final SmallRuns.Evolve RECORDED = SmallRuns.evolve("--seed", "6", "--population", "4", "--lifespan", "48",
            "--generations", Integer.toString(GENERATIONS), "--threads", "1", "--record");

    @RegisterExtension
    static final SmallRuns.Evolved UNINTERRUPTED = RECORDED.evolved();

    @TempDir
    Path temp;

    @Test
    void killedWhileRecordingAndResumedItEndsWithEveryGif() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("killed"));
        Process process = GeneticReanimation.start(temp.resolve("logs"), RECORDED.args(folder));
        // The GIF of a generation is written first: kill as the next one is being recorded.
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.bestGifFileName(8), process::isAlive)).isTrue();
        process.destroyForcibly();
        process.waitFor();
        GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", folder.toString(), "--record");
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        UNINTERRUPTED.assertResumedTo(folder);
    }

    @Test
    void aStoppedRecordingRunSaysHowToResumeItRecordingAndNamesTheCompleteGenerations() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("terminated"));
        Path logs = temp.resolve("logs");
        Process process = GeneticReanimation.start(logs, RECORDED.args(folder));
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.bestGifFileName(5), process::isAlive)).isTrue();
        process.destroy();
        assertThat(process.waitFor()).isEqualTo(128 + 15);
        String out = Files.readString(logs.resolve("out.txt"));
        assertThat(Files.readString(logs.resolve("err.txt"))).isEmpty();
        java.util.regex.Matcher stopped = java.util.regex.Pattern.compile("Stopped: generations 0\\.\\.(\\d+) are complete in "
                + java.util.regex.Pattern.quote(folder.toString()) + "; continue it with:\n  genetic-reanimation evolve --resume "
                + java.util.regex.Pattern.quote(folder.toString()) + " --record\n$").matcher(out);
        assertThat(stopped.find()).as(out).isTrue();
        int complete = Integer.parseInt(stopped.group(1));
        List<String> statsLines = Files.readAllLines(folder.resolve(RunFolder.STATS));
        assertThat(statsLines).as("the generations said to be complete are").hasSize(complete + 2);
        for (int g = 0; g <= complete; g++) {
            assertThat(folder.resolve(RunFolder.bestGifFileName(g))).exists();
        }
    }

    @Test
    void aGifThatCannotBeWrittenKeepsItsGenerationIncomplete() throws Exception {
        Path folder = temp.resolve("blocked");
        RunFolder.create(folder, SmallRuns.config(GENERATIONS, 4, 48, 6), SmallRuns.VERSION).claim().close();
        Files.createDirectories(folder.resolve(RunFolder.bestGifFileName(1)));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString(), "--record");
        assertThat(result.exitCode()).isEqualTo(ExitCode.FAILURE);
        assertThat(result.err()).hasLineCount(1).contains(RunFolder.bestGifFileName(1) + ": is a folder, not a regular file")
                .contains("generation 0 is complete").endsWith(" --record\n");
        assertThat(Files.readAllLines(folder.resolve(RunFolder.STATS))).hasSize(2);
        assertThat(folder.resolve(RunFolder.generationFileName(1))).doesNotExist();
    }
}
