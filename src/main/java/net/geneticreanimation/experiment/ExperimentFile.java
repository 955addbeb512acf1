package net.geneticreanimation.experiment;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InputFiles;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.SettingsFile;

/**
 * Reads experiment files. The format, documented in {@code docs/experiments.md}:
 * <pre>
 * # comment (also !)
 * seeds = 1-20          # required: the seeds every arm runs, A-B or one seed
 * generations = 50      # optional: generations per run (default: the built-in default)
 * lifespan = 4000       # any setting above the first arm applies to every arm
 *
 * [baseline]            # an arm: a name, then the settings it changes, one per line
 *
 * [strong-gravity]
 * gravity = 100
 * </pre>
 * Every key is a key of {@code config/default.properties}; {@code seed} is set by
 * {@code seeds}, and {@code generations} for the whole experiment only. Every value is checked
 * as the run will use it, so a bad file is refused before any run starts, with
 * {@code file:line: problem}. Stateless and thread-safe.
 */
public final class ExperimentFile {
    static final String SEEDS_KEY = "seeds";
    private static final int MAX_BYTES = 1024 * 1024;

    private ExperimentFile() {
    }

    /**
     * Reads and checks an experiment file.
     *
     * @throws InputFileException      if a line is malformed: {@code file:line: problem}
     * @throws InvalidSettingException if a setting's value is out of range: {@code file:line: problem}
     */
    public static Experiment read(Path file) throws InputFileException, InvalidSettingException {
        List<String> lines = readLines(file);
        SettingValues base = SettingsFile.defaults();
        Seeds seeds = null;
        List<Arm> arms = new ArrayList<>();
        String armName = null;
        SettingValues armValues = null;
        List<String> armChanges = null;
        Set<Setting<?>> setAbove = new LinkedHashSet<>();
        Set<Setting<?>> setInArm = new LinkedHashSet<>();
        for (int i = 0; i < lines.size(); i++) {
            int number = i + 1;
            String line = withoutComment(lines.get(i)).strip();
            if (line.isEmpty()) {
                continue;
            }
            if (line.startsWith("[")) {
                if (!line.endsWith("]")) {
                    throw new InputFileException(file, number, "expected an arm as [name], found '" + excerpt(line) + "'");
                }
                if (armName != null) {
                    arms.add(new Arm(armName, armValues, armChanges));
                }
                armName = line.substring(1, line.length() - 1).strip();
                if (!Arm.NAME.matcher(armName).matches()) {
                    throw new InputFileException(file, number, "an arm's name is its folder: use letters, digits, "
                            + "'.', '_' and '-' (not first), at most 64; found '" + excerpt(armName) + "'");
                }
                for (Arm earlier : arms) {
                    if (earlier.name().equals(armName)) {
                        throw new InputFileException(file, number, "arm '" + armName + "' is named twice");
                    }
                }
                armValues = SettingValues.empty();
                armChanges = new ArrayList<>();
                setInArm.clear();
                continue;
            }
            int equals = line.indexOf('=');
            if (equals < 0) {
                throw new InputFileException(file, number, "expected key = value or [arm], found '" + excerpt(line) + "'");
            }
            String key = line.substring(0, equals).strip();
            String value = line.substring(equals + 1).strip();
            String origin = file + ":" + number;
            if (key.equals(SEEDS_KEY)) {
                if (armName != null) {
                    throw new InputFileException(file, number, "seeds are the experiment's: set them above the first arm");
                }
                if (seeds != null) {
                    throw new InputFileException(file, number, "'seeds' is set twice");
                }
                seeds = Seeds.parse(value);
                if (seeds == null) {
                    throw new InputFileException(file, number, "expected seeds as A-B (0 <= A <= B, at most "
                            + Seeds.MAX_COUNT + " seeds) or one seed, found '" + excerpt(value) + "'");
                }
                continue;
            }
            Setting<?> setting = Setting.ofKey(key).orElseThrow(() -> new InputFileException(file, number,
                    "unknown setting '" + excerpt(key) + "' (the keys are those of config/default.properties, and seeds)"));
            if (setting == Setting.SEED) {
                throw new InputFileException(file, number, "each run's seed comes from 'seeds'; set seeds = A-B instead");
            }
            String given = value;
            if (setting == Setting.BODY) {
                value = besideTheFile(file, value);
            }
            if (armName == null) {
                if (!setAbove.add(setting)) {
                    throw new InputFileException(file, number, "'" + key + "' is set twice");
                }
                base = base.with(setting, value, origin);
            } else {
                if (setting == Setting.GENERATIONS) {
                    throw new InputFileException(file, number, "every arm runs the same generations: set them above "
                            + "the first arm");
                }
                if (!setInArm.add(setting)) {
                    throw new InputFileException(file, number, "'" + key + "' is set twice in arm '" + armName + "'");
                }
                armValues = armValues.with(setting, value, origin);
                armChanges.add(key + "=" + given);
            }
        }
        if (seeds == null) {
            throw new InputFileException(file, 0, "sets no seeds; add a line such as 'seeds = 1-20' above the first arm");
        }
        if (armName == null) {
            throw new InputFileException(file, 0, "names no arm; add one as a line '[name]', then its settings");
        }
        arms.add(new Arm(armName, armValues, armChanges));
        int generations = generations(base);
        Experiment experiment = new Experiment(file, base, arms, seeds, generations);
        for (Arm arm : arms) {
            check(experiment, arm);
        }
        return experiment;
    }

    /** Checks every value of {@code arm} as its runs will read them; a value's origin is its file:line. */
    private static void check(Experiment experiment, Arm arm) throws InvalidSettingException {
        experiment.configOf(arm, experiment.seeds().first());
    }

    /** The experiment's generations, checked as every setting is: its origin (file:line) and its range. */
    private static int generations(SettingValues base) throws InvalidSettingException {
        SettingValues.Value value = base.get(Setting.GENERATIONS);
        return Setting.GENERATIONS.parse(value);
    }

    /**
     * A body file's path as the runs read it: a relative one is the experiment file's neighbour,
     * whatever folder a run (or a task of {@code --tasks}) starts in; anything else as it is.
     */
    private static String besideTheFile(Path file, String value) {
        return BodyFile.pathIn(value).filter(path -> !path.isAbsolute())
                .map(path -> file.toAbsolutePath().resolveSibling(path).normalize().toString()).orElse(value);
    }

    private static String withoutComment(String line) {
        String stripped = line.strip();
        if (stripped.startsWith("#") || stripped.startsWith("!")) {
            return "";
        }
        int hash = line.indexOf(" #");
        return hash >= 0 ? line.substring(0, hash) : line;
    }

    private static List<String> readLines(Path file) throws InputFileException {
        String text = new String(InputFiles.read(file, MAX_BYTES, "experiment file"), StandardCharsets.ISO_8859_1);
        if (text.startsWith("\u00ef\u00bb\u00bf")) {
            text = text.substring(3);
        }
        return text.lines().toList();
    }

    private static String excerpt(String text) {
        String shown = text.length() > 40 ? text.substring(0, 40) + "..." : text;
        return shown.replaceAll("[^\\x20-\\x7e]", "?");
    }
}
