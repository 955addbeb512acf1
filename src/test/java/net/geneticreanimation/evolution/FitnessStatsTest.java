package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;

class FitnessStatsTest {
    private static Individual scored(Score score) {
        return new Individual(TestPopulations.constant(0, 4), score);
    }

    @Test
    void statisticsCoverCompletedCreaturesAndCountFailures() {
        FitnessStats stats = FitnessStats.of(List.of(
                scored(Score.of(-2)), scored(Score.failure()), scored(Score.of(4)), scored(Score.of(7))));
        assertThat(stats).isEqualTo(new FitnessStats(-2, 3, 7, 1, 4));
    }

    @Test
    void aGenerationWhereEveryoneFailedReportsTheFailureFitness() {
        FitnessStats stats = FitnessStats.of(List.of(scored(Score.failure()), scored(Score.failure())));
        assertThat(stats.failed()).isEqualTo(2);
        assertThat(stats.max()).isEqualTo(Score.FAILED_FITNESS);
    }

    @Test
    void scoresAreNeverNaNAndFailureIsExactlyTheFailureFitness() {
        assertThatThrownBy(() -> Score.of(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Score.of(Double.POSITIVE_INFINITY)).isInstanceOf(IllegalArgumentException.class);
        assertThat(Score.fromRecorded(Score.FAILED_FITNESS)).isEqualTo(Score.failure());
        assertThat(Score.fromRecorded(12.5)).isEqualTo(Score.of(12.5));
    }
}
