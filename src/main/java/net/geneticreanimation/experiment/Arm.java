package net.geneticreanimation.experiment;

import java.util.List;
import java.util.regex.Pattern;
import net.geneticreanimation.io.SettingValues;

/**
 * One arm of an experiment: a name (its folder under the experiment's folder) and the settings
 * it changes from the experiment's base. Immutable.
 *
 * @param name      letters, digits, '.', '_' and '-', not starting with '.' or '-'
 * @param overrides the settings it changes, each with its origin ({@code file:line})
 * @param changes   those settings as written, {@code key=value}, in file order, for reports
 */
public record Arm(String name, SettingValues overrides, List<String> changes) {
    static final Pattern NAME = Pattern.compile("[A-Za-z0-9_][A-Za-z0-9._-]{0,63}");

    public Arm {
        if (!NAME.matcher(name).matches()) {
            throw new IllegalArgumentException("not an arm name: " + name);
        }
        changes = List.copyOf(changes);
    }

    /** The changes in one line: {@code gravity=100, friction=0.5}, or {@code (base settings)}. */
    public String describe() {
        return changes.isEmpty() ? "(base settings)" : String.join(", ", changes);
    }
}
