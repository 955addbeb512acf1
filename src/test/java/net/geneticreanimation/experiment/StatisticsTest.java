package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class StatisticsTest {
    /**
     * Hollander and Wolfe, Nonparametric Statistical Methods (1973), p. 69: permeability
     * constants of the human chorioamnion at term (x) and between 12 and 26 weeks (y). The
     * book gives the rank-sum W = 35 for x, and the exact one-sided p-value 0.1272, so the
     * two-sided one is 0.2544 (also the example of R's wilcox.test).
     */
    private static final double[] AT_TERM = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
    private static final double[] EARLY = {1.15, 0.88, 0.90, 0.74, 1.21};

    @Test
    void theMannWhitneyTestGivesTheTextbooksExactPValue() {
        assertThat(Statistics.mannWhitneyP(AT_TERM, EARLY)).isCloseTo(0.2544, within(0.00005));
        assertThat(Statistics.mannWhitneyP(EARLY, AT_TERM)).as("two-sided: symmetric")
                .isCloseTo(0.2544, within(0.00005));
    }

    @Test
    void theVarghaDelaneyAIsUOverTheNumberOfPairs() {
        // U for x = W = 35 of the 10 x 5 = 50 pairs (Vargha and Delaney 2000: A = U / (m n)).
        assertThat(Statistics.varghaDelaneyA(AT_TERM, EARLY)).isEqualTo(35.0 / 50);
        assertThat(Statistics.varghaDelaneyA(EARLY, AT_TERM)).isEqualTo(15.0 / 50);
    }

    @Test
    void tiesCountHalfInTheEffectSize() {
        assertThat(Statistics.varghaDelaneyA(new double[] {1, 2}, new double[] {2, 3})).isEqualTo(0.5 / 4);
        assertThat(Statistics.effectName(0.5)).isEqualTo("negligible");
        assertThat(Statistics.effectName(0.60)).isEqualTo("small");
        assertThat(Statistics.effectName(0.30)).isEqualTo("medium");
        assertThat(Statistics.effectName(0.71)).isEqualTo("large");
    }

    @Test
    void identicalSamplesShowNoDifference() {
        assertThat(Statistics.mannWhitneyP(new double[] {3, 3, 3}, new double[] {3, 3})).isEqualTo(1.0);
    }

    @Test
    void withTiesTheNormalApproximationIsUsed() {
        // Ties rule out the exact test. By hand: the ranks of x are 1, 2.5, 2.5, 4.5, 6.5, so
        // U = 17 - 15 = 2 against a mean of 12.5; the tie-corrected variance is
        // 25/12 * (11 - 24/90) = 22.36; with the continuity correction z = (10.5 - 0.5) / 4.729
        // = 2.1147, two-sided p = 0.0345 (as R's default wilcox.test computes with ties).
        double[] x = {1, 2, 2, 3, 4};
        double[] y = {3, 4, 5, 5, 6};
        assertThat(Statistics.mannWhitneyP(x, y)).isCloseTo(0.0345, within(0.00005));
    }

    @Test
    void percentilesInterpolateAsRsDefault() {
        double[] values = {7, 1, 3, 5};
        // R: quantile(c(7, 1, 3, 5), c(0.25, 0.5, 0.75)) gives 2.5, 4, 5.5.
        assertThat(Statistics.percentile(values, 25)).isEqualTo(2.5);
        assertThat(Statistics.median(values)).isEqualTo(4.0);
        assertThat(Statistics.percentile(values, 75)).isEqualTo(5.5);
    }

    @Test
    void holmsAdjustmentStepsDownFromTheSmallestPValue() {
        // m = 3: the smallest times 3, the next times 2 (never below the one before), the largest times 1.
        double[] adjusted = Statistics.holm(new double[] {0.04, Double.NaN, 0.01, 0.03});
        assertThat(adjusted[2]).isCloseTo(0.03, within(1e-12));
        assertThat(adjusted[3]).isCloseTo(0.06, within(1e-12));
        assertThat(adjusted[0]).isCloseTo(0.06, within(1e-12));
        assertThat(adjusted[1]).isNaN();
    }
}
