package net.geneticreanimation.sim;

import java.util.Arrays;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;

/**
 * The gaps' lengths over a life, to tell whether waves of contraction and extension run along
 * the body, as in an earthworm's peristalsis: how far each gap's length swings, and the delay
 * between one gap's swings and the next one's.
 *
 * <p>A gap's length is {@link BodyDefinition#gapLengthPx}: from the centre of one part's facing end
 * to the next one's. Its <em>swing</em> is the distance between the 10th and 90th percentile of
 * its length, so that a rare jolt does not count. The <em>lag</em> from gap i to gap i + 1 is the
 * delay τ, within ±{@link #MAX_LAG_STEPS}, at which gap i + 1's length now best matches (has the
 * largest Pearson correlation with) gap i's τ steps before: positive when a wave runs from the
 * tail to the head, negative from the head to the tail. Not thread-safe: feed it from one thread.
 */
final class LengthWaves {
    /** The longest delay looked for, steps: one second, more than half the period of any wave seen. */
    static final int MAX_LAG_STEPS = 60;
    /** A peak of the correlation counts if it reaches this share of the highest. */
    static final double PEAK_SHARE = 0.8;

    private final BodyDefinition body;
    private final int gaps;
    private double[][] lengths;
    private int steps;

    LengthWaves(BodyDefinition body) {
        this.body = body;
        this.gaps = body.jointCount();
        this.lengths = new double[gaps][256];
    }

    void observe(Pose pose) {
        if (steps == lengths[0].length) {
            for (int gap = 0; gap < gaps; gap++) {
                lengths[gap] = Arrays.copyOf(lengths[gap], 2 * steps);
            }
        }
        for (int gap = 0; gap < gaps; gap++) {
            lengths[gap][steps] = body.gapLengthPx(gap, pose);
        }
        steps++;
    }

    /** The median over the gaps of each gap's swing, px; 0 with no gap or no step. */
    double medianSwingPx() {
        if (gaps == 0 || steps == 0) {
            return 0;
        }
        double[] swings = new double[gaps];
        for (int gap = 0; gap < gaps; gap++) {
            double[] sorted = Arrays.copyOf(lengths[gap], steps);
            Arrays.sort(sorted);
            swings[gap] = MotionSummary.percentile(sorted, 90) - MotionSummary.percentile(sorted, 10);
        }
        Arrays.sort(swings);
        return MotionSummary.percentile(swings, 50);
    }

    /** The lag from each gap to the next, steps (one fewer than the gaps); empty with fewer than two gaps. */
    int[] lags() {
        int[] lags = new int[Math.max(0, gaps - 1)];
        for (int gap = 0; gap + 1 < gaps; gap++) {
            lags[gap] = lag(lengths[gap], lengths[gap + 1]);
        }
        return lags;
    }

    /**
     * Whether one wave runs the whole length: every lag at least one step and all of the same sign.
     */
    boolean travels() {
        int[] lags = lags();
        if (lags.length == 0) {
            return false;
        }
        int sign = Integer.signum(lags[0]);
        for (int lag : lags) {
            if (lag == 0 || Integer.signum(lag) != sign) {
                return false;
            }
        }
        return true;
    }

    /**
     * The τ at which b[t] best matches a[t − τ]: of the peaks of the correlation over τ that
     * reach {@link #PEAK_SHARE} of the highest, the one nearest τ = 0 (0 if there is none). A wave repeats, so its
     * correlation peaks once per period; the nearest peak is its delay within half a period.
     */
    private int lag(double[] a, double[] b) {
        double[] correlation = new double[2 * MAX_LAG_STEPS + 1];
        double highest = Double.NEGATIVE_INFINITY;
        for (int tau = -MAX_LAG_STEPS; tau <= MAX_LAG_STEPS; tau++) {
            int from = Math.max(0, tau);
            int to = Math.min(steps, steps + tau);
            double c = correlation(a, from - tau, b, from, to - from);
            correlation[tau + MAX_LAG_STEPS] = c;
            if (c > highest) {
                highest = c;
            }
        }
        int best = 0;
        boolean found = false;
        // Only inside the window: a correlation still rising at ±MAX_LAG_STEPS has no peak there.
        for (int i = 1; i + 1 < correlation.length; i++) {
            double c = correlation[i];
            // A flat series (NaN) has no peak.
            boolean peak = c >= PEAK_SHARE * highest && c >= correlation[i - 1] && c >= correlation[i + 1];
            int tau = i - MAX_LAG_STEPS;
            if (peak && (!found || Math.abs(tau) < Math.abs(best))) {
                best = tau;
                found = true;
            }
        }
        return best;
    }

    /** Pearson correlation of a[aFrom..aFrom+n) and b[bFrom..bFrom+n); NaN if either is flat or n < 2. */
    private static double correlation(double[] a, int aFrom, double[] b, int bFrom, int n) {
        if (n < 2) {
            return Double.NaN;
        }
        double meanA = 0;
        double meanB = 0;
        for (int i = 0; i < n; i++) {
            meanA += a[aFrom + i];
            meanB += b[bFrom + i];
        }
        meanA /= n;
        meanB /= n;
        double ab = 0;
        double aa = 0;
        double bb = 0;
        for (int i = 0; i < n; i++) {
            double da = a[aFrom + i] - meanA;
            double db = b[bFrom + i] - meanB;
            ab += da * db;
            aa += da * da;
            bb += db * db;
        }
        return aa == 0 || bb == 0 ? Double.NaN : ab / Math.sqrt(aa * bb);
    }
}
