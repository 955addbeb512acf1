package net.geneticreanimation.creature;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The value of every joint drive's parameters ({@link JointKind#parameters}), whichever joint a
 * run uses, so that a run's settings hold them all. Immutable; validated: each value in its
 * parameter's range.
 */
public final class DriveSettings {
    private final Map<DriveParameter, Double> values;

    private DriveSettings(Map<DriveParameter, Double> values) {
        this.values = values;
    }

    /** Every parameter at its default. */
    public static DriveSettings defaults() {
        Map<DriveParameter, Double> values = new LinkedHashMap<>();
        for (DriveParameter parameter : JointKind.allParameters()) {
            values.put(parameter, parameter.defaultValue());
        }
        return new DriveSettings(values);
    }

    /** The value of {@code parameter}. */
    public double get(DriveParameter parameter) {
        Double value = values.get(parameter);
        if (value == null) {
            throw new IllegalArgumentException("no joint drive declares " + parameter.key());
        }
        return value;
    }

    /** These settings with {@code parameter} at {@code value}, which must be in its range. */
    public DriveSettings with(DriveParameter parameter, double value) {
        get(parameter);
        if (!parameter.allows(value)) {
            throw new IllegalArgumentException(parameter.key() + " must be in [" + parameter.min() + ", "
                    + parameter.max() + "], was " + value);
        }
        Map<DriveParameter, Double> copy = new LinkedHashMap<>(values);
        copy.put(parameter, value);
        return new DriveSettings(copy);
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof DriveSettings that && values.equals(that.values);
    }

    @Override
    public int hashCode() {
        return values.hashCode();
    }

    @Override
    public String toString() {
        return values.toString();
    }
}
