package net.geneticreanimation.io;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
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
    /** Where the built-in defaults are written out for users to read and copy. */
    public static final Path DEFAULTS_FILE = Path.of("config", "default.properties");
    static final int MAX_LINES = 10_000;
    static final long MAX_BYTES = 1024 * 1024;
    /** The first line of every settings file this program writes for a run (and only for a run). */
    public static final String RUN_HEADER = "# Every setting that affects this run's results: replay and resume read this file.";
    private static final int COMMENT_WIDTH = 96;
    private static final String DEFAULTS_HEADER = """
            # Genetic Reanimation: the built-in defaults. The program declares every setting once (its
            # key, range, default and meaning); this file is written from those declarations, and a test
            # keeps the two equal. Override any of these with `--config FILE` (a file of the same form,
            # any subset of keys) or with the command-line option of the same name, --key. Lengths are
            # in the original's pixels.
            """;

    private SettingsFile() {
    }

    /** The built-in defaults, as declared by {@link Setting}; origins are lines of {@link #DEFAULTS_FILE}. */
    public static SettingValues defaults() {
        try {
            return parse(DEFAULTS_FILE, defaultsText());
        } catch (InputFileException e) {
            throw new IllegalStateException("built-in defaults are malformed: " + e.getMessage(), e);
        }
    }

    /** The text of {@link #DEFAULTS_FILE}: every setting with its meaning, range and default, by group. */
    public static String defaultsText() {
        StringBuilder text = new StringBuilder(DEFAULTS_HEADER);
        Setting.Group group = null;
        for (Setting<?> setting : Setting.values()) {
            if (setting.group() != group) {
                group = setting.group();
                text.append("\n# --- ").append(group.title()).append(" ---\n");
            }
            appendComment(text, setting.help() + " Allowed: " + setting.type().range() + ".");
            text.append(setting.key()).append('=').append(setting.defaultText()).append('\n');
        }
        return text.toString();
    }

    private static void appendComment(StringBuilder text, String comment) {
        StringBuilder line = new StringBuilder("#");
        for (String word : comment.split(" ")) {
            if (line.length() + 1 + word.length() > COMMENT_WIDTH && line.length() > 1) {
                text.append(line).append('\n');
                line = new StringBuilder("#");
            }
            line.append(' ').append(word);
        }
        text.append(line).append('\n');
    }

    /**
     * The values a {@code run.properties} stands for: those it holds, and for every setting it
     * lacks that was added after its model version, the value that means the behaviour from
     * before that setting existed. Settings every run's file holds are not completed.
     */
    public static SettingValues readRun(Path file) throws InputFileException {
        SettingValues values = SettingValues.empty();
        for (Setting<?> setting : Setting.values()) {
            if (setting.valueBeforeItExisted() != null) {
                values = values.with(setting, setting.valueBeforeItExisted(), file + " (no " + setting.key() + ")");
            }
        }
        return values.overriddenBy(read(file));
    }

    /** Reads a settings file; any subset of the keys may be present. */
    public static SettingValues read(Path file) throws InputFileException {
        byte[] bytes = InputFiles.read(file, MAX_BYTES, "settings file");
        return parse(file, Numbers.withoutByteOrderMark(new String(bytes, StandardCharsets.ISO_8859_1)));
    }

    static SettingValues parse(Path file, String text) throws InputFileException {
        Map<Setting<?>, SettingValues.Value> values = new LinkedHashMap<>();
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
            Setting<?> setting = Setting.ofKey(key).orElseThrow(() -> new InputFileException(file, lineNumber,
                    "unknown setting '" + Numbers.excerpt(key) + "'"));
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
        text.append(RUN_HEADER).append('\n');
        text.append(VERSION_KEY).append('=').append(version).append('\n');
        Map<Setting<?>, String> values = config.toValues();
        for (Setting<?> setting : Setting.values()) {
            text.append(setting.key()).append('=').append(values.get(setting)).append('\n');
        }
        return text.toString();
    }
}
