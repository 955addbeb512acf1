package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class MutationTest {
    private static final Genome PARENT = TestPopulations.constant(0.25, 25);

    @Test
    void rateZeroChangesNothing() {
        assertThat(new Mutation(0).mutate(PARENT, new SplittableRandom(1))).isEqualTo(PARENT);
    }

    @Test
    void rateOneReplacesEveryGeneWithAUniformValue() {
        Genome mutated = new Mutation(1).mutate(PARENT, new SplittableRandom(1));
        for (int i = 0; i < 25; i++) {
            assertThat(mutated.gene(i)).isNotEqualTo(0.25).isBetween(-1.0, 1.0);
        }
    }

    @Test
    void mutatedCountFollowsTheBinomialDistribution() {
        // 10 000 genomes x 25 genes at rate 0.01: Binomial(250 000, 0.01), mean 2500, sd 49.7.
        // Seeded; the bound of 4 sd is exceeded with probability below 1e-4.
        Mutation mutation = new Mutation(0.01);
        SplittableRandom random = new SplittableRandom(5);
        long mutated = 0;
        for (int g = 0; g < 10_000; g++) {
            Genome child = mutation.mutate(PARENT, random);
            for (int i = 0; i < 25; i++) {
                if (child.gene(i) != 0.25) {
                    mutated++;
                }
            }
        }
        assertThat((double) mutated).isBetween(2500 - 4 * 49.7, 2500 + 4 * 49.7);
    }

    @Test
    void replacementValuesAreUniformOnMinusOneToOne() {
        // Ten equal bins, 9 degrees of freedom: critical value 27.88 at p = 0.001. Seeded.
        Mutation mutation = new Mutation(1);
        SplittableRandom random = new SplittableRandom(8);
        long[] bins = new long[10];
        for (int g = 0; g < 4000; g++) {
            Genome child = mutation.mutate(PARENT, random);
            for (int i = 0; i < 25; i++) {
                bins[Math.min(9, (int) ((child.gene(i) + 1) / 0.2))]++;
            }
        }
        double[] uniform = new double[10];
        java.util.Arrays.fill(uniform, 0.1);
        assertThat(ChiSquare.statistic(bins, uniform)).isLessThan(27.88);
    }

    @Test
    void rejectsRatesOutsideZeroToOne() {
        assertThatThrownBy(() -> new Mutation(1.5)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Mutation(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }
}
