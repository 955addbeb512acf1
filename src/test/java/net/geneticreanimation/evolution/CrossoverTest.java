package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class CrossoverTest {
    private static final Genome FIRST = TestPopulations.constant(0.5, 25);
    private static final Genome SECOND = TestPopulations.constant(-0.5, 25);

    @Test
    void childTakesGenesBeforeTheCutFromTheFirstParentAndTheRestFromTheSecond() {
        Genome child = Crossover.cutAt(FIRST, SECOND, 7);
        for (int i = 0; i < 25; i++) {
            assertThat(child.gene(i)).isEqualTo(i < 7 ? 0.5 : -0.5);
        }
    }

    @Test
    void cutZeroCopiesTheSecondParent() {
        assertThat(Crossover.cutAt(FIRST, SECOND, 0)).isEqualTo(SECOND);
    }

    @Test
    void everyChildIsAPrefixOfOneParentAndASuffixOfTheOther() {
        SplittableRandom random = new SplittableRandom(3);
        for (int trial = 0; trial < 500; trial++) {
            Genome child = Crossover.cross(FIRST, SECOND, random);
            int cut = cutOf(child);
            for (int i = 0; i < 25; i++) {
                assertThat(child.gene(i)).isEqualTo(i < cut ? 0.5 : -0.5);
            }
        }
    }

    @Test
    void cutIsUniformOverZeroToLengthMinusOne() {
        // 25 possible cuts, 24 degrees of freedom: critical value 51.18 at p = 0.001. Seeded.
        SplittableRandom random = new SplittableRandom(11);
        long[] counts = new long[25];
        for (int i = 0; i < 50_000; i++) {
            counts[cutOf(Crossover.cross(FIRST, SECOND, random))]++;
        }
        double[] uniform = new double[25];
        java.util.Arrays.fill(uniform, 1.0 / 25);
        assertThat(ChiSquare.statistic(counts, uniform)).isLessThan(51.18);
        assertThat(java.util.Arrays.stream(counts).min().orElseThrow()).isPositive();
    }

    @Test
    void rejectsParentsOfDifferentLengths() {
        assertThatThrownBy(() -> Crossover.cutAt(FIRST, TestPopulations.constant(0, 24), 1))
                .hasMessageContaining("differ in length");
    }

    private static int cutOf(Genome child) {
        int cut = 0;
        while (cut < child.length() && child.gene(cut) == 0.5) {
            cut++;
        }
        return cut;
    }
}
