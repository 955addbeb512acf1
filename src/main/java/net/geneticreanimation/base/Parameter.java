package net.geneticreanimation.base;

import java.util.Objects;

/**
 * A setting as the record or component that owns it declares it, beside its values (as
 * {@code PhysicsSettings.RESTITUTION}): its key, its range when it is a number, its default,
 * the placeholder of its value in help, its help and the window's label for it. The settings,
 * their files, the command-line options, the window's fields and the owner's own checks are all
 * made from this one declaration ({@code io.Setting} adds where a value goes in a run's
 * settings); a setting whose values are names, a flag or a file has no range here, its type
 * (the kinds it names) being its range. Immutable and thread-safe.
 *
 * @param key         the setting's key, e.g. {@code restitution}; the option is {@code --key}
 * @param range       the numbers allowed, or null for a setting whose type is its range
 * @param defaultText the built-in default, as a settings file writes it
 * @param paramLabel  the placeholder for the value in help, e.g. {@code N}
 * @param help        what it means, in a sentence or two
 * @param label       the window's name for it: the key in words, or with its unit
 */
public record Parameter(String key, Range range, String defaultText, String paramLabel, String help, String label)
        implements Keyed {
    public Parameter {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(defaultText, "defaultText");
        Objects.requireNonNull(paramLabel, "paramLabel");
        Objects.requireNonNull(help, "help");
        Objects.requireNonNull(label, "label");
        if (range != null && !range.allows(Double.parseDouble(defaultText))) {
            throw new IllegalArgumentException(key + ": the default " + defaultText + " is out of its range");
        }
    }

    /**
     * The numbers a setting allows: whole numbers in {@code min..max}, or decimals in
     * {@code [min, max]}, as help and error messages write them.
     */
    public record Range(double min, double max, boolean whole) {
        public Range {
            if (!(min <= max) || !Double.isFinite(min) || !Double.isFinite(max)) {
                throw new IllegalArgumentException("a range must be finite and not empty, was [" + min + ", " + max
                        + "]");
            }
        }

        /** Whether {@code value} is in it (a whole number's too must be whole). */
        public boolean allows(double value) {
            return value >= min && value <= max && (!whole || value == Math.rint(value));
        }

        /** As help and messages write it: {@code 1..1000} or {@code [0.0, 1.0]}. */
        public String text() {
            return whole ? (long) min + ".." + (long) max : "[" + min + ", " + max + "]";
        }
    }

    /** A whole-number setting in {@code min..max}, labelled in the window by its key in words. */
    public static Parameter whole(String key, long min, long max, String defaultText, String paramLabel,
                                  String help) {
        return new Parameter(key, new Range(min, max, true), defaultText, paramLabel, help, words(key));
    }

    /** A decimal setting in {@code [min, max]}, labelled in the window by its key in words. */
    public static Parameter decimal(String key, double min, double max, String defaultText, String paramLabel,
                                    String help) {
        return new Parameter(key, new Range(min, max, false), defaultText, paramLabel, help, words(key));
    }

    /** A setting whose type is its range (names, a flag, a seed, a file), labelled by its key in words. */
    public static Parameter typed(String key, String defaultText, String paramLabel, String help) {
        return new Parameter(key, null, defaultText, paramLabel, help, words(key));
    }

    /** This declaration with another label in the window, such as one with a unit. */
    public Parameter labelled(String windowLabel) {
        return new Parameter(key, range, defaultText, paramLabel, help, windowLabel);
    }

    private static String words(String key) {
        return key.replace('-', ' ');
    }

    /** The range; only for a number's declaration. */
    public Range numbers() {
        if (range == null) {
            throw new IllegalStateException(key + " is not a number");
        }
        return range;
    }

    /**
     * {@code value}, checked against the range: the owner's own check, so that no record writes
     * the range again. The message is the settings' own, {@code key must be in RANGE, was VALUE}.
     */
    public double check(double value) {
        if (!numbers().allows(value)) {
            throw new IllegalArgumentException(key + " must be in " + range.text() + ", was " + value);
        }
        return value;
    }

    /** {@code value}, checked against the range, as {@link #check(double)}. */
    public int check(int value) {
        if (!numbers().allows(value)) {
            throw new IllegalArgumentException(key + " must be in " + range.text() + ", was " + value);
        }
        return value;
    }

    /** The default of a decimal setting. */
    public double defaultDecimal() {
        return Double.parseDouble(defaultText);
    }

    /** The default of a whole-number setting. */
    public int defaultWhole() {
        return Integer.parseInt(defaultText);
    }
}
