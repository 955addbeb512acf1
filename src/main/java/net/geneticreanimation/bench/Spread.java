package net.geneticreanimation.bench;

import java.util.Arrays;

/**
 * The median of repeated measurements of one figure, with the smallest and largest seen, so
 * that a result always shows how much it varied. Immutable.
 */
public record Spread(double median, double min, double max) {
    public Spread {
        if (!(min <= median && median <= max)) {
            throw new IllegalArgumentException("need min <= median <= max, got " + min + ", " + median + ", " + max);
        }
    }

    /** The spread of {@code values}; the median of an even count is the mean of the middle two. */
    public static Spread of(double[] values) {
        if (values.length == 0) {
            throw new IllegalArgumentException("no values");
        }
        double[] sorted = values.clone();
        Arrays.sort(sorted);
        int middle = sorted.length / 2;
        double median = sorted.length % 2 == 1 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
        return new Spread(median, sorted[0], sorted[sorted.length - 1]);
    }

    /** Every value divided by {@code divisor} (positive). */
    public Spread dividedBy(double divisor) {
        return new Spread(median / divisor, min / divisor, max / divisor);
    }
}
