package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** Runs here against the original's, generation by generation: the bests, the U test and the effect size. */
class EvolutionComparisonTest {
    @Test
    void eachGenerationAskedForIsComparedInTheOrderAsked() {
        double[][] ours = {{10, 20, 30}, {40, 50, 60}};
        double[][] theirs = {{1, 2, 3}, {45, 55, 65}};

        EvolutionComparison comparison = EvolutionComparison.of(List.of(1, 0), g -> ours[g], g -> theirs[g]);

        assertThat(comparison.rows()).extracting(EvolutionComparison.Row::generation).containsExactly(1, 0);
        EvolutionComparison.Row zero = comparison.rows().get(1);
        assertThat(zero.ours()).containsExactly(10, 20, 30);
        assertThat(zero.theirs()).containsExactly(1, 2, 3);
        assertThat(zero.a()).as("every run here better").isEqualTo(1.0);
        assertThat(zero.p()).isEqualTo(Statistics.mannWhitneyP(ours[0], theirs[0]));
        assertThat(comparison.rows().get(0).a()).isEqualTo(Statistics.varghaDelaneyA(ours[1], theirs[1]))
                .isLessThan(0.5);
    }

    @Test
    void aRowKeepsItsOwnCopies() {
        double[] ours = {1, 2};
        EvolutionComparison.Row row = new EvolutionComparison.Row(0, ours, new double[] {3}, 0.5, 0.5);
        ours[0] = 99;
        row.ours()[1] = 99;

        assertThat(row.ours()).containsExactly(1, 2);
    }

    @Test
    void theMedianAndQuartilesAreRoundedToWholePixels() {
        assertThat(EvolutionComparison.medianAndQuartiles(new double[] {1, 2, 3, 4, 100.4}))
                .isEqualTo(String.format(java.util.Locale.ROOT, "%.0f (%.0f to %.0f)", 3.0,
                        Statistics.percentile(new double[] {1, 2, 3, 4, 100.4}, 25),
                        Statistics.percentile(new double[] {1, 2, 3, 4, 100.4}, 75)))
                .startsWith("3 (");
    }
}
