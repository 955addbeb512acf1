package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class CrossoverKindTest {
    private static final int LENGTH = 10;
    private static final Genome FIRST = TestPopulations.constant(0.5, LENGTH);
    private static final Genome SECOND = TestPopulations.constant(-0.5, LENGTH);

    @Test
    void onePointDrawsExactlyWhatTheOriginalsCrossoverDraws() {
        Genome a = Genome.random(LENGTH, new SplittableRandom(1));
        Genome b = Genome.random(LENGTH, new SplittableRandom(2));
        for (long seed = 0; seed < 200; seed++) {
            assertThat(CrossoverKind.ONE_POINT.cross(a, b, new SplittableRandom(seed)))
                    .isEqualTo(Crossover.cross(a, b, new SplittableRandom(seed)));
        }
    }

    @Test
    void everyChildGeneIsAParentsGeneInItsPlaceAndTwoPointTakesOneBlock() {
        Genome a = Genome.random(LENGTH, new SplittableRandom(3));
        Genome b = Genome.random(LENGTH, new SplittableRandom(4));
        SplittableRandom random = new SplittableRandom(5);
        for (CrossoverKind kind : CrossoverKind.values()) {
            for (int n = 0; n < 500; n++) {
                Genome child = kind.cross(a, b, random);
                for (int i = 0; i < LENGTH; i++) {
                    assertThat(child.gene(i)).isIn(a.gene(i), b.gene(i));
                }
            }
        }
        for (int n = 0; n < 500; n++) {
            Genome child = CrossoverKind.TWO_POINT.cross(FIRST, SECOND, random);
            int switches = 0;
            for (int i = 1; i < LENGTH; i++) {
                switches += child.gene(i) != child.gene(i - 1) ? 1 : 0;
            }
            assertThat(switches).isLessThanOrEqualTo(2);
            assertThat(child.gene(LENGTH - 1)).isEqualTo(-0.5);
        }
    }

    @Test
    void twoPointTakesEachPlaceFromTheFirstParentAsOftenAsTheCutsSay() {
        // Place i lies in [min(a, b), max(a, b)) with probability 2 (i + 1)(L - 1 - i) / L^2.
        int children = 40_000;
        long[] fromFirst = fromFirst(CrossoverKind.TWO_POINT, children, new SplittableRandom(6));
        for (int i = 0; i < LENGTH; i++) {
            double p = 2.0 * (i + 1) * (LENGTH - 1 - i) / (LENGTH * LENGTH);
            double sd = Math.sqrt(children * p * (1 - p));
            // Seeded; 4 sd on each of 10 places is exceeded with probability below 1e-3.
            assertThat((double) fromFirst[i]).isBetween(children * p - 4 * sd - 1e-9, children * p + 4 * sd + 1e-9);
        }
    }

    @Test
    void uniformTakesEachGeneFromEitherParentWithProbabilityOneHalf() {
        int children = 40_000;
        long[] fromFirst = fromFirst(CrossoverKind.UNIFORM, children, new SplittableRandom(7));
        double sd = Math.sqrt(children * 0.25);
        for (int i = 0; i < LENGTH; i++) {
            // Seeded; 4 sd on each of 10 places is exceeded with probability below 1e-3.
            assertThat((double) fromFirst[i]).isBetween(children / 2.0 - 4 * sd, children / 2.0 + 4 * sd);
        }
    }

    private static long[] fromFirst(CrossoverKind kind, int children, SplittableRandom random) {
        long[] counts = new long[LENGTH];
        for (int n = 0; n < children; n++) {
            Genome child = kind.cross(FIRST, SECOND, random);
            for (int i = 0; i < LENGTH; i++) {
                counts[i] += child.gene(i) == 0.5 ? 1 : 0;
            }
        }
        return counts;
    }
}
