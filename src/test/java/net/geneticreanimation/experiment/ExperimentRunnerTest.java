package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.Folders;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A small real experiment carried out through the API: each run the same as the ordinary run of
 * its settings, a rerun doing nothing, and its results read back (ExperimentResults) from the folders.
 */
class ExperimentRunnerTest {
    @TempDir
    Path temp;

    private Experiment experiment() throws Exception {
        Path file = Files.writeString(temp.resolve("small.properties"), """
                seeds = 1-2
                generations = 2
                population = 4
                lifespan = 40
                [base]
                [light]
                gravity = 5
                """);
        return ExperimentFile.read(file);
    }

    @Test
    void everyRunIsTheOrdinaryRunOfItsSettingsAndARerunDoesNothing() throws Exception {
        Experiment experiment = experiment().only(experiment().arm("light").orElseThrow());
        Path out = temp.resolve("out");
        List<String> heard = Collections.synchronizedList(new ArrayList<>());

        int carriedOut = new ExperimentRunner(experiment, out, 2, SmallRuns.VERSION).run(new ExperimentRunner.Observer() {
            @Override
            public void planned(int runs, int finished, long generations, long generationsDone) {
                heard.add("planned " + runs + " " + finished + " " + generations + " " + generationsDone);
            }

            @Override
            public void runDone(Experiment.Task task) {
                heard.add("done " + task);
            }
        });

        assertThat(carriedOut).isEqualTo(2);
        assertThat(heard).startsWith("planned 2 0 4 0").contains("done light/seed-1", "done light/seed-2").hasSize(3);
        for (Experiment.Task task : experiment.tasks()) {
            Path ordinary = SmallRuns.run(experiment.config(task), temp.resolve("ordinary-" + task.seed()));
            Folders.assertIdentical(task.folder(out), ordinary);
        }
        assertThat(new ExperimentRunner(experiment, out, 1, SmallRuns.VERSION).run(new ExperimentRunner.Observer() {
        })).isZero();
        assertThatThrownBy(() -> new ExperimentRunner(experiment, out, 0, SmallRuns.VERSION))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("jobs must be at least 1, was 0");
    }

    @Test
    void theResultsAreTheFinishedRunsArmByArmAndARunOfOtherSettingsIsRefused() throws Exception {
        Experiment experiment = experiment();
        Path out = temp.resolve("out");
        new ExperimentRunner(experiment.only(experiment.arm("base").orElseThrow()), out, 1, SmallRuns.VERSION)
                .run(new ExperimentRunner.Observer() {
                });

        List<ArmResult> arms = ExperimentResults.read(experiment, out);

        assertThat(arms).extracting(a -> a.arm().name()).containsExactly("base", "light");
        ArmResult base = arms.get(0);
        assertThat(base.runs()).hasSize(2);
        assertThat(base.expected()).isEqualTo(2);
        assertThat(arms.get(1).runs()).as("not run yet").isEmpty();
        List<String> stats = Files.readAllLines(out.resolve("base/seed-1").resolve(RunFolder.STATS));
        assertThat(base.runs().get(0).finalBest()).isEqualTo(Double.parseDouble(stats.get(2).split(",")[3]));
        assertThat(base.runs().get(0).gait()).isNotEmpty();

        // The light arm's first folder holding base's run: other settings.
        Folders.copy(out.resolve("base/seed-1"), out.resolve("light/seed-1"));
        assertThatThrownBy(() -> ExperimentResults.read(experiment, out)).isInstanceOf(InputFileException.class)
                .hasMessageContaining("holds a run of other settings than arm 'light' with seed 1 of ");
    }

    @Test
    void aBestThatDoesNotReplayToItsRecordedFitnessIsRefused() throws Exception {
        Experiment experiment = experiment();
        Experiment.Task task = experiment.tasks().get(0);
        Path run = SmallRuns.run(experiment.config(task), temp.resolve("run"));
        Path best = run.resolve(RunFolder.bestFileName(1));
        assertThat(ExperimentResults.replayBest(best, experiment.config(task)).fitness()).isFinite();

        List<String> lines = new ArrayList<>(Files.readAllLines(best, java.nio.charset.StandardCharsets.ISO_8859_1));
        int line = net.geneticreanimation.io.PopulationFile.FIRST_INDIVIDUAL_LINE - 1;
        String[] tokens = lines.get(line).split(" ");
        tokens[3] = tokens[3].equals("0.5") ? "-0.5" : "0.5";
        lines.set(line, String.join(" ", tokens) + " ");
        Files.writeString(best, String.join("\n", lines) + "\n", java.nio.charset.StandardCharsets.ISO_8859_1);

        assertThatThrownBy(() -> ExperimentResults.replayBest(best, experiment.config(task)))
                .isInstanceOf(InputFileException.class).hasMessageContaining(": replays to fitness ")
                .hasMessageContaining("was the run made by another version of the model?");
    }
}
