package net.geneticreanimation.evolution;

/** Pearson's chi-square statistic, for the seeded statistical tests of the operators. */
final class ChiSquare {
    private ChiSquare() {
    }

    static double statistic(long[] observed, double[] expectedProbabilities) {
        long total = 0;
        for (long o : observed) {
            total += o;
        }
        double chi = 0;
        for (int i = 0; i < observed.length; i++) {
            double expected = total * expectedProbabilities[i];
            chi += (observed[i] - expected) * (observed[i] - expected) / expected;
        }
        return chi;
    }
}
