package net.geneticreanimation.creature;

import java.util.Objects;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;

/**
 * A number a joint drive takes from the settings, declared by the drive itself (as
 * {@link Servo#GAIN}): its key, range, default and help. The settings, their files, the
 * command-line options and the window are made from these declarations, through
 * {@link JointKind#parameters}. Immutable and thread-safe.
 *
 * @param key           the setting's key, e.g. {@code servo-gain}; named after the drive
 * @param min           the smallest value allowed
 * @param max           the largest value allowed; with {@code timesStrength}, also the cap on the
 *                      value times the joint strength
 * @param defaultText   the default, as a settings file writes it
 * @param paramLabel    the placeholder in help, e.g. {@code PER_S}
 * @param help          what it means, in a sentence or two, starting with the joint it is for
 * @param timesStrength whether the joint strength multiplies it (a torque or force cap)
 * @param inFirstModel  whether every run's settings hold it; if not, a run's file without it
 *                      means its default, which no run from before it existed read (none had its drive)
 */
public record DriveParameter(String key, double min, double max, String defaultText, String paramLabel, String help,
                             boolean timesStrength, boolean inFirstModel) implements Keyed {
    public DriveParameter {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(paramLabel, "paramLabel");
        Objects.requireNonNull(help, "help");
        if (!(min <= max) || !Double.isFinite(min) || !Double.isFinite(max)) {
            throw new IllegalArgumentException(key + ": the range must be finite and not empty, was [" + min + ", "
                    + max + "]");
        }
        double value = Double.parseDouble(defaultText);
        if (!(value >= min && value <= max)) {
            throw new IllegalArgumentException(key + ": the default " + defaultText + " is out of its range");
        }
    }

    /** This parameter as a setting's declaration (key, range, default, placeholder, help), as every other setting is declared. */
    public Parameter declaration() {
        return Parameter.decimal(key, min, max, defaultText, paramLabel, help);
    }

    /** The default value. */
    public double defaultValue() {
        return Double.parseDouble(defaultText);
    }

    /** Whether {@code value} is in range. */
    public boolean allows(double value) {
        return value >= min && value <= max;
    }
}
