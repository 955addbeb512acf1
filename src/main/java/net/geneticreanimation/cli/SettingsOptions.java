package net.geneticreanimation.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.SettingsFile;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;

/**
 * The options that set a run's results. Precedence, lowest first: the built-in
 * {@code config/default.properties}, then {@code --config FILE}, then options given on the
 * command line. Help shows the built-in defaults.
 */
public final class SettingsOptions {
    @CommandLine.Spec(CommandLine.Spec.Target.MIXEE)
    private CommandSpec mixee;

    @Option(names = "--config", paramLabel = "FILE",
            description = "Settings file overriding the built-in defaults (same keys as config/default.properties).")
    Path config;

    @Option(names = "--generations", paramLabel = "N", description = "Generations to run, counting generation 0 (default: ${DEFAULT-VALUE}).")
    Integer generations;

    @Option(names = "--population", paramLabel = "N", description = "Individuals per generation, at least 2 (default: ${DEFAULT-VALUE}).")
    Integer population;

    @Option(names = "--crossover-rate", paramLabel = "RATE", description = "Share of a generation made by crossover, in [0, 1] (default: ${DEFAULT-VALUE}).")
    Double crossoverRate;

    @Option(names = "--mutation-rate", paramLabel = "RATE", description = "Probability that a weight is replaced, in [0, 1] (default: ${DEFAULT-VALUE}).")
    Double mutationRate;

    @Option(names = "--lifespan", paramLabel = "STEPS", description = "Physics steps per creature, at least 1 (default: ${DEFAULT-VALUE}).")
    Integer lifespan;

    @Option(names = "--tournament-size", paramLabel = "N", description = "Individuals per tournament (default: ${DEFAULT-VALUE}).")
    Integer tournamentSize;

    @Option(names = "--elite", paramLabel = "N", description = "Fittest individuals kept unchanged (default: ${DEFAULT-VALUE}).")
    Integer elite;

    @Option(names = "--seed", paramLabel = "SEED", description = "Seed of the run's random source (default: ${DEFAULT-VALUE}).")
    Long seed;

    @Option(names = "--joint", paramLabel = "KIND", description = "How the segments are joined and driven: "
            + "original (the 2009 program's rod and spring), servo (a stiff revolute servo) or revolute-spring "
            + "(a revolute motor pushing with the original spring's torque); see docs/model.md "
            + "(default: ${DEFAULT-VALUE}).")
    String joint;

    /** Supplies help's defaults from the built-in settings. */
    static final class Defaults implements CommandLine.IDefaultValueProvider {
        @Override
        public String defaultValue(CommandLine.Model.ArgSpec argSpec) {
            if (argSpec instanceof CommandLine.Model.OptionSpec option) {
                Setting setting = Setting.ofKey(option.longestName().replaceFirst("^--", ""));
                if (setting != null) {
                    return SettingsFile.defaults().get(setting).text();
                }
            }
            return null;
        }
    }

    /** The config file given with --config, if any. */
    public Optional<Path> configFile() {
        return Optional.ofNullable(config);
    }

    /** Whether {@code setting}'s option was given on the command line. */
    public boolean given(Setting setting) {
        return mixee.commandLine().getParseResult().hasMatchedOption("--" + setting.key());
    }

    /**
     * Refuses, as a usage error, what {@code --resume} cannot take: the options of this mixin
     * (a resumed run keeps its own settings) and {@code others}, the other conflicting options
     * given (such as "--out").
     */
    public void refuseWithResume(List<String> others) {
        List<String> conflicting = new ArrayList<>();
        for (Setting setting : Setting.values()) {
            if (given(setting)) {
                conflicting.add("--" + setting.key());
            }
        }
        configFile().ifPresent(file -> conflicting.add("--config"));
        conflicting.addAll(others);
        if (!conflicting.isEmpty()) {
            throw new CommandLine.ParameterException(mixee.commandLine(), "--resume continues with the run's own "
                    + "settings and folder; it cannot be combined with " + String.join(", ", conflicting));
        }
    }

    /** The run config: {@code base}, overridden by --config, overridden by the options given. */
    public RunConfig resolve(SettingValues base) throws InputFileException, InvalidSettingException {
        SettingValues values = base;
        if (config != null) {
            values = values.overriddenBy(SettingsFile.read(config));
        }
        return RunConfig.from(values.overriddenBy(explicitOptions()));
    }

    private SettingValues explicitOptions() {
        SettingValues values = SettingValues.empty();
        Object[][] options = {
                {Setting.GENERATIONS, generations}, {Setting.POPULATION, population},
                {Setting.CROSSOVER_RATE, crossoverRate}, {Setting.MUTATION_RATE, mutationRate},
                {Setting.LIFESPAN, lifespan}, {Setting.TOURNAMENT_SIZE, tournamentSize},
                {Setting.ELITE, elite}, {Setting.SEED, seed}, {Setting.JOINT, joint}};
        for (Object[] option : options) {
            Setting setting = (Setting) option[0];
            if (given(setting)) {
                values = values.with(setting, String.valueOf(option[1]), "--" + setting.key());
            }
        }
        return values;
    }
}
