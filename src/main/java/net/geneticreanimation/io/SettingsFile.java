package net.geneticreanimation.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * Reads and writes settings files: {@code key=value} lines, {@code #} or {@code !} comments,
 * blank lines. Deliberately simpler than {@link java.util.Properties} (no continuation lines,
 * no escapes) so that every value can be traced to its line and every problem reported as
 * {@code file:line: problem}. Stateless and thread-safe.
 */
public final class SettingsFile {
    /** Keys that may appear in a settings file without affecting results. */
    public static final String VERSION_KEY = "version";
    static final String DEFAULTS_RESOURCE = "default.properties";
    static final int MAX_LINES = 10_000;
    static final long MAX_BYTES = 1024 * 1024;

    private SettingsFile() {
    }

    /** The built-in defaults, {@code config/default.properties} as shipped in the jar. */
    public static SettingValues defaults() {
        try (InputStream in = SettingsFile.class.getResourceAsStream(DEFAULTS_RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException("built-in " + DEFAULTS_RESOURCE + " is missing from the build");
            }
            String text = new String(in.readAllBytes(), StandardCharsets.UTF_8);
            SettingValues values = parse(Path.of("config", DEFAULTS_RESOURCE), text);
            for (Setting setting : Setting.values()) {
                if (!values.has(setting)) {
                    throw new IllegalStateException("built-in defaults lack '" + setting.key() + "'");
                }
            }
            return values;
        } catch (IOException | InputFileException e) {
            throw new IllegalStateException("built-in defaults are unreadable: " + e.getMessage(), e);
        }
    }

    /** Reads a settings file; any subset of the keys may be present. */
    public static SettingValues read(Path file) throws InputFileException {
        byte[] bytes = InputFiles.read(file, MAX_BYTES, "settings file");
        return parse(file, Numbers.withoutByteOrderMark(new String(bytes, StandardCharsets.ISO_8859_1)));
    }

    static SettingValues parse(Path file, String text) throws InputFileException {
        Map<Setting, SettingValues.Value> values = new EnumMap<>(Setting.class);
        String version = null;
        List<String> lines = text.lines().toList();
        if (lines.size() > MAX_LINES) {
            throw new InputFileException(file, MAX_LINES + 1, "too many lines for a settings file");
        }
        for (int i = 0; i < lines.size(); i++) {
            int lineNumber = i + 1;
            String line = lines.get(i).strip();
            if (line.isEmpty() || line.startsWith("#") || line.startsWith("!")) {
                continue;
            }
            int equals = line.indexOf('=');
            if (equals < 0) {
                throw new InputFileException(file, lineNumber, "expected key=value, found '" + Numbers.excerpt(line) + "'");
            }
            String key = line.substring(0, equals).strip();
            String value = line.substring(equals + 1).strip();
            if (key.equals(VERSION_KEY)) {
                version = version == null ? value : version;
                continue;
            }
            Setting setting = Setting.ofKey(key);
            if (setting == null) {
                throw new InputFileException(file, lineNumber, "unknown setting '" + Numbers.excerpt(key) + "'");
            }
            if (values.containsKey(setting)) {
                throw new InputFileException(file, lineNumber, "'" + key + "' is set twice");
            }
            values.put(setting, new SettingValues.Value(value, file + ":" + lineNumber));
        }
        return new SettingValues(values, version == null ? "" : version);
    }

    /** The text of a settings file holding every setting of {@code config}, in a fixed order. */
    public static String format(RunConfig config, String version) {
        StringBuilder text = new StringBuilder();
        text.append("# Every setting that affects this run's results: replay and resume read this file.\n");
        text.append(VERSION_KEY).append('=').append(version).append('\n');
        Map<Setting, String> values = config.toValues();
        for (Setting setting : Setting.values()) {
            text.append(setting.key()).append('=').append(values.get(setting)).append('\n');
        }
        return text.toString();
    }
}
