package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import org.junit.jupiter.api.Test;

/** A generation's spread of fitness: percentiles over the worms that completed. */
class FitnessBandsTest {
    private static List<Individual> scored(double... fitness) {
        List<Individual> individuals = new ArrayList<>();
        for (double f : fitness) {
            individuals.add(new Individual(new Genome(new double[] {0}), Score.of(f)));
        }
        return individuals;
    }

    @Test
    void percentilesInterpolateBetweenTheNearestRanks() {
        FitnessBands bands = FitnessBands.of(scored(10, 9, 8, 7, 6, 5, 4, 3, 2, 1)).orElseThrow();
        assertThat(bands.p10()).isEqualTo(1.9, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(bands.p25()).isEqualTo(3.25, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(bands.p50()).isEqualTo(5.5, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(bands.p75()).isEqualTo(7.75, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(bands.p90()).isEqualTo(9.1, org.assertj.core.data.Offset.offset(1e-12));
    }

    @Test
    void failedWormsAreLeftOutAndAllFailedHasNoBands() {
        List<Individual> some = scored(1, 3);
        some.add(new Individual(new Genome(new double[] {0}), Score.failure()));
        assertThat(FitnessBands.of(some).orElseThrow().p50()).isEqualTo(2);
        assertThat(FitnessBands.of(List.of(new Individual(new Genome(new double[] {0}), Score.failure())))).isEmpty();
    }
}
