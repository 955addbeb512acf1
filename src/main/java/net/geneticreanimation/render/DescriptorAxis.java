package net.geneticreanimation.render;

import java.util.Locale;
import java.util.Objects;

/**
 * One axis of a map or a scatter of behaviours: the descriptor's name and the range it spans,
 * low end first. Immutable.
 */
public record DescriptorAxis(String name, double low, double high) {
    public DescriptorAxis {
        Objects.requireNonNull(name, "name");
        if (!Double.isFinite(low) || !Double.isFinite(high) || !(low < high)) {
            throw new IllegalArgumentException("an axis spans a finite range, low below high: " + low + ".." + high);
        }
    }

    /** Where {@code value} lies on the axis: 0 at its low end, 1 at its high end (outside 0..1 beyond them). */
    public double fraction(double value) {
        return (value - low) / (high - low);
    }

    /** A value as an axis label: as few decimals as the range needs ("0", "0.25", "120"). */
    public String label(double value) {
        double span = high - low;
        int decimals = span >= 100 ? 0 : span >= 10 ? 1 : span >= 1 ? 2 : 3;
        String text = String.format(Locale.ROOT, "%." + decimals + "f", value);
        if (text.contains(".")) {
            text = text.replaceAll("0+$", "").replaceAll("\\.$", "");
        }
        return text.equals("-0") ? "0" : text;
    }
}
