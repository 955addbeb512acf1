package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** scripts/summarize-runs.sh merges the run folders of a sweep into one CSV. */
class SummarizeRunsScriptTest {
    @TempDir
    Path sweep;

    private void evolve(Path out, String seed, String mutationRate) {
        int code = Main.run(new String[] {"evolve", "--seed", seed, "--mutation-rate", mutationRate,
                "--generations", "2", "--lifespan", "30", "--threads", "1", "--out", out.toString()},
                new PrintWriter(new StringWriter()), new PrintWriter(new StringWriter()));
        assertThat(code).isZero();
    }

    private Process summarize(String... folders) throws IOException {
        List<String> command = new ArrayList<>(List.of("bash", "scripts/summarize-runs.sh"));
        command.addAll(List.of(folders));
        return new ProcessBuilder(command).start();
    }

    @Test
    void printsOneLineOfSettingsAndLastGenerationPerRunFolder() throws Exception {
        Path first = sweep.resolve("seed-3");
        Path second = sweep.resolve("seed-4");
        evolve(first, "3", "0.02");
        evolve(second, "4", "0.05");
        Process process = summarize(first.toString(), second.toString());
        String output = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(process.waitFor()).isZero();
        List<String> lines = output.lines().toList();
        assertThat(lines).hasSize(3);
        assertThat(lines.get(0)).startsWith("folder,seed,population,crossover-rate,mutation-rate,lifespan,generations-done");
        String lastStats = Files.readAllLines(first.resolve("stats.csv")).get(2);
        String minMeanMaxFailed = lastStats.substring(lastStats.indexOf(',') + 1);
        assertThat(lines.get(1)).isEqualTo(first + ",3,10,0.7,0.02,30,2," + minMeanMaxFailed);
        assertThat(lines.get(2)).startsWith(second + ",4,10,0.7,0.05,30,2,");
    }

    @Test
    void refusesAFolderThatHoldsNoRun() throws Exception {
        Process process = summarize(sweep.toString());
        String error = new String(process.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(process.waitFor()).isEqualTo(2);
        assertThat(error.strip()).contains(sweep + ": not a run folder").doesNotContain("\n");
    }
}
