package net.geneticreanimation.io;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Raw setting values, each with where it came from ({@code file:line} or {@code --option}),
 * before they are checked, and the program version a settings file records (or ""). Layers combine with {@link #overriddenBy}. Immutable.
 */
public final class SettingValues {
    /** A raw value and its origin. */
    public record Value(String text, String origin) {
    }

    private final Map<Setting<?>, Value> values;
    private final String version;

    SettingValues(Map<Setting<?>, Value> values, String version) {
        this.values = new LinkedHashMap<>(values);
        this.version = version;
    }

    SettingValues(Map<Setting<?>, Value> values) {
        this(values, "");
    }

    public static SettingValues empty() {
        return new SettingValues(new LinkedHashMap<>());
    }

    public boolean has(Setting<?> setting) {
        return values.containsKey(setting);
    }

    /** The version line of the settings file these values were read from, or "" if it has none. */
    public String version() {
        return version;
    }

    public Value get(Setting<?> setting) {
        Value value = values.get(setting);
        if (value == null) {
            throw new IllegalStateException("no value for " + setting.key());
        }
        return value;
    }

    /** These values with {@code setting} set to {@code text}, from {@code origin}. */
    public SettingValues with(Setting<?> setting, String text, String origin) {
        Map<Setting<?>, Value> copy = new LinkedHashMap<>();
        copy.putAll(values);
        copy.put(setting, new Value(text, origin));
        return new SettingValues(copy, version);
    }

    /** These values, with every value (and the version) that {@code overrides} has taking precedence. */
    public SettingValues overriddenBy(SettingValues overrides) {
        Map<Setting<?>, Value> copy = new LinkedHashMap<>();
        copy.putAll(values);
        copy.putAll(overrides.values);
        return new SettingValues(copy, overrides.version.isEmpty() ? version : overrides.version);
    }
}
