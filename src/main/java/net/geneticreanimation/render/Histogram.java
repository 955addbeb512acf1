package net.geneticreanimation.render;

/**
 * Counts of values in equal bins over their range; NaN values (failed simulations) are counted
 * aside. Immutable.
 *
 * @param counts per bin, lowest first
 * @param low    the lowest finite value
 * @param high   the highest
 * @param failed how many values were NaN
 */
public record Histogram(int[] counts, double low, double high, int failed) {
    public Histogram {
        counts = counts.clone();
    }

    @Override
    public int[] counts() {
        return counts.clone();
    }

    /** {@code values} in {@code bins} bins over their finite range. */
    public static Histogram of(double[] values, int bins) {
        if (bins < 1) {
            throw new IllegalArgumentException("a histogram needs a bin, was " + bins);
        }
        double low = Double.POSITIVE_INFINITY;
        double high = Double.NEGATIVE_INFINITY;
        int failed = 0;
        for (double v : values) {
            if (Double.isNaN(v)) {
                failed++;
            } else {
                low = Math.min(low, v);
                high = Math.max(high, v);
            }
        }
        int[] counts = new int[bins];
        Histogram empty = new Histogram(counts, low, high, failed);
        for (double v : values) {
            if (!Double.isNaN(v)) {
                counts[empty.binOf(v)]++;
            }
        }
        return new Histogram(counts, low, high, failed);
    }

    /** The bin {@code value} falls in (the highest value in the last bin). */
    public int binOf(double value) {
        if (!(high > low)) {
            return 0;
        }
        int bin = (int) Math.floor((value - low) / (high - low) * counts.length);
        return Math.max(0, Math.min(counts.length - 1, bin));
    }

    /** The count of the fullest bin. */
    public int most() {
        int most = 0;
        for (int c : counts) {
            most = Math.max(most, c);
        }
        return most;
    }

    /** How many values are finite. */
    public int finite() {
        int n = 0;
        for (int c : counts) {
            n += c;
        }
        return n;
    }
}
