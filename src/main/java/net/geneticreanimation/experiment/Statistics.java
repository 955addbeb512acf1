package net.geneticreanimation.experiment;

import java.util.Arrays;
import org.hipparchus.stat.descriptive.rank.Percentile;
import org.hipparchus.stat.inference.MannWhitneyUTest;

/**
 * The statistics of experiment reports, from a kept library (Hipparchus) where one exists.
 * Stateless and thread-safe.
 */
public final class Statistics {
    private Statistics() {
    }

    /**
     * The {@code p}-th percentile (0 < p <= 100) of {@code values}, interpolating linearly
     * between order statistics: R's default (type 7) and spreadsheets' PERCENTILE.INC.
     */
    public static double percentile(double[] values, double p) {
        if (values.length == 0) {
            return Double.NaN;
        }
        return new Percentile().withEstimationType(Percentile.EstimationType.R_7).evaluate(values.clone(), p);
    }

    public static double median(double[] values) {
        return percentile(values, 50);
    }

    /**
     * The two-sided p-value of the Mann–Whitney U test (Wilcoxon rank-sum test) that {@code x}
     * and {@code y} come from the same distribution: exact when the samples hold 50 values or
     * fewer in all and no ties, else the normal approximation with a correction for ties. NaN
     * when a sample is empty; 1 when every value of both is the same (no evidence either way).
     */
    public static double mannWhitneyP(double[] x, double[] y) {
        if (x.length == 0 || y.length == 0) {
            return Double.NaN;
        }
        if (allEqual(x, y)) {
            return 1;
        }
        return new MannWhitneyUTest().mannWhitneyUTest(x.clone(), y.clone());
    }

    /**
     * The Vargha–Delaney A effect size: the probability that a value drawn from {@code x} is
     * larger than one drawn from {@code y}, ties counting half. 0.5 is no effect; Vargha and
     * Delaney (2000) call 0.56, 0.64 and 0.71 (and their mirrors below 0.5) small, medium and
     * large. NaN when a sample is empty.
     */
    public static double varghaDelaneyA(double[] x, double[] y) {
        if (x.length == 0 || y.length == 0) {
            return Double.NaN;
        }
        double wins = 0;
        for (double a : x) {
            for (double b : y) {
                wins += a > b ? 1 : a == b ? 0.5 : 0;
            }
        }
        return wins / ((double) x.length * y.length);
    }

    /** The effect size's name by Vargha and Delaney's thresholds: negligible, small, medium or large. */
    public static String effectName(double a) {
        if (Double.isNaN(a)) {
            return "n/a";
        }
        // Rounded as the thresholds are given, so that 0.71 and 0.29 are both large.
        double larger = Math.round(1000 * Math.max(a, 1 - a)) / 1000.0;
        if (larger < 0.56) {
            return "negligible";
        }
        return larger < 0.64 ? "small" : larger < 0.71 ? "medium" : "large";
    }

    /**
     * Holm's step-down adjustment of {@code p} for multiple comparisons: controls the chance of
     * any false positive among them at the level chosen. NaN values are left out and stay NaN.
     */
    public static double[] holm(double[] p) {
        Integer[] order = new Integer[p.length];
        int m = 0;
        for (int i = 0; i < p.length; i++) {
            order[i] = i;
            if (!Double.isNaN(p[i])) {
                m++;
            }
        }
        Arrays.sort(order, (a, b) -> Double.compare(nanLast(p[a]), nanLast(p[b])));
        double[] adjusted = new double[p.length];
        Arrays.fill(adjusted, Double.NaN);
        double running = 0;
        for (int rank = 0; rank < m; rank++) {
            int i = order[rank];
            running = Math.max(running, Math.min(1, (m - rank) * p[i]));
            adjusted[i] = running;
        }
        return adjusted;
    }

    private static double nanLast(double value) {
        return Double.isNaN(value) ? Double.POSITIVE_INFINITY : value;
    }

    private static boolean allEqual(double[] x, double[] y) {
        double first = x[0];
        return Arrays.stream(x).allMatch(v -> v == first) && Arrays.stream(y).allMatch(v -> v == first);
    }
}
