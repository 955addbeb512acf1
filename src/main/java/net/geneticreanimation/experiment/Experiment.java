package net.geneticreanimation.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;

/**
 * An experiment: arms (settings to compare), each run once per seed for the same number of
 * generations, every run an ordinary run folder {@code <out>/<arm>/seed-<s>}. The first arm is
 * the baseline the report compares the others with. Immutable.
 *
 * @param file        the experiment file it was read from
 * @param base        every setting, before an arm's changes: the built-in defaults with the
 *                    file's settings above its first arm
 * @param arms        at least one, names distinct
 * @param seeds       the seeds every arm runs
 * @param generations generations per run, counting generation 0
 */
public record Experiment(Path file, SettingValues base, List<Arm> arms, Seeds seeds, int generations) {
    public Experiment {
        arms = List.copyOf(arms);
        if (arms.isEmpty()) {
            throw new IllegalArgumentException("an experiment needs an arm");
        }
        RunConfig.GENERATIONS.check(generations);
    }

    /** One run of the experiment. */
    public record Task(Arm arm, long seed) {
        /** Its folder under the experiment's folder {@code out}. */
        public Path folder(Path out) {
            return out.resolve(arm.name()).resolve("seed-" + seed);
        }

        @Override
        public String toString() {
            return arm.name() + "/seed-" + seed;
        }
    }

    /** Every run, arm by arm, seed by seed. */
    public List<Task> tasks() {
        List<Task> tasks = new ArrayList<>();
        for (Arm arm : arms) {
            for (long seed : seeds.list()) {
                tasks.add(new Task(arm, seed));
            }
        }
        return List.copyOf(tasks);
    }

    /** The arm called {@code name}, if any. */
    public Optional<Arm> arm(String name) {
        return arms.stream().filter(a -> a.name().equals(name)).findFirst();
    }

    /** This experiment with other seeds (for a quick trial, or one task of an array job). */
    public Experiment withSeeds(Seeds other) {
        return new Experiment(file, base, arms, other, generations);
    }

    /** This experiment with another number of generations. */
    public Experiment withGenerations(int other) {
        return new Experiment(file, base, arms, seeds, other);
    }

    /** This experiment with only {@code arm}. */
    public Experiment only(Arm arm) {
        return only(List.of(arm));
    }

    /** This experiment with only {@code chosen}, in that order: the first is then the baseline. */
    public Experiment only(List<Arm> chosen) {
        return new Experiment(file, base, chosen, seeds, generations);
    }

    /** The settings of one run: exactly those {@code evolve} would use with the same values. */
    public RunConfig config(Task task) {
        try {
            return configOf(task.arm(), task.seed());
        } catch (InvalidSettingException e) {
            // The file's settings were checked when it was read, and seeds and generations are in range.
            throw new IllegalStateException("settings checked when read are invalid: " + e.getMessage(), e);
        }
    }

    RunConfig configOf(Arm arm, long seed) throws InvalidSettingException {
        SettingValues values = base.overriddenBy(arm.overrides())
                .with(Setting.SEED, Long.toString(seed), "seed " + seed)
                .with(Setting.GENERATIONS, Integer.toString(generations), "generations " + generations);
        return RunConfig.from(values);
    }
}
