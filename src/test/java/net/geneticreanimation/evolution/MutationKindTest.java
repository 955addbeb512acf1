package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class MutationKindTest {
    @Test
    void uniformDrawsExactlyWhatTheOriginalsMutationDraws() {
        Genome parent = Genome.random(25, new SplittableRandom(1));
        for (long seed = 0; seed < 200; seed++) {
            assertThat(MutationKind.UNIFORM.mutate(parent, 0.2, 0.1, new SplittableRandom(seed)))
                    .isEqualTo(new Mutation(0.2).mutate(parent, new SplittableRandom(seed)));
        }
    }

    @Test
    void gaussianStaysInRangeAndRateZeroChangesNothing() {
        Genome edge = TestPopulations.constant(0.99, 25);
        SplittableRandom random = new SplittableRandom(2);
        for (int n = 0; n < 1000; n++) {
            Genome child = MutationKind.GAUSSIAN.mutate(edge, 1, 2.0, random);
            for (int i = 0; i < 25; i++) {
                assertThat(child.gene(i)).isBetween(-1.0, 1.0);
            }
        }
        assertThat(MutationKind.GAUSSIAN.mutate(edge, 0, 0.5, random)).isEqualTo(edge);
    }

    @Test
    void gaussianStepsHaveMeanZeroAndTheSigmaAsked() {
        // 100 000 steps of sigma 0.1 from 0 (clipping at 10 sd never happens): the sample mean has
        // sd 3.2e-4, the sample variance sd 4.5e-5 about 0.01. Seeded; 4 sd bounds.
        Genome zero = TestPopulations.constant(0, 25);
        SplittableRandom random = new SplittableRandom(3);
        double sum = 0;
        double squares = 0;
        int n = 0;
        for (int g = 0; g < 4000; g++) {
            Genome child = MutationKind.GAUSSIAN.mutate(zero, 1, 0.1, random);
            for (int i = 0; i < 25; i++) {
                sum += child.gene(i);
                squares += child.gene(i) * child.gene(i);
                n++;
            }
        }
        assertThat(sum / n).isBetween(-4 * 3.2e-4, 4 * 3.2e-4);
        assertThat(squares / n).isBetween(0.01 - 4 * 4.5e-5, 0.01 + 4 * 4.5e-5);
    }

    @Test
    void gaussianTouchesGenesAtTheRate() {
        // 10 000 genomes x 25 genes at rate 0.01: Binomial(250 000, 0.01), mean 2500, sd 49.7. Seeded.
        Genome parent = TestPopulations.constant(0.25, 25);
        SplittableRandom random = new SplittableRandom(4);
        long touched = 0;
        for (int g = 0; g < 10_000; g++) {
            Genome child = MutationKind.GAUSSIAN.mutate(parent, 0.01, 0.1, random);
            for (int i = 0; i < 25; i++) {
                touched += child.gene(i) != 0.25 ? 1 : 0;
            }
        }
        assertThat((double) touched).isBetween(2500 - 4 * 49.7, 2500 + 4 * 49.7);
    }

    @Test
    void refusesASigmaOfZeroOrBeyondTheGeneRange() {
        Genome parent = TestPopulations.constant(0.25, 25);
        assertThat(MutationKind.sigmaProblem(0)).isNotNull();
        assertThat(MutationKind.sigmaProblem(2.5)).isNotNull();
        assertThat(MutationKind.sigmaProblem(Double.NaN)).isNotNull();
        assertThat(MutationKind.sigmaProblem(0.1)).isNull();
        assertThatThrownBy(() -> MutationKind.GAUSSIAN.mutate(parent, 0.1, 0, new SplittableRandom(1)))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> GaSettings.builder().mutation(MutationKind.GAUSSIAN)
                .mutationSigma(0).build()).isInstanceOf(IllegalArgumentException.class);
    }
}
