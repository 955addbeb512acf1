package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import org.junit.jupiter.api.Test;

/** A finished run: its bests per generation, its last generation's numbers and its failures. */
class RunResultTest {
    @Test
    void theBestsAreEachGenerationsMaximumAndTheFinalOnesTheLastGenerations() {
        RunResult run = ResultsFixtures.run(1, "crawling", 2, 10, 30, 25);

        assertThat(run.best(0)).isEqualTo(10);
        assertThat(run.best(1)).isEqualTo(30);
        assertThat(run.finalBest()).isEqualTo(25);
        assertThat(run.finalMean()).isEqualTo(20);
        assertThat(run.failedWorms()).isEqualTo(2);
    }

    @Test
    void aRunWithoutAGenerationIsRefused() {
        assertThatThrownBy(() -> new RunResult(new Experiment.Task(ResultsFixtures.BASE, 3), List.of(), "crawling",
                BodyDefinition.WORM)).isInstanceOf(IllegalArgumentException.class).hasMessage("base/seed-3 has no generation");
    }
}
