package net.geneticreanimation.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ReadFiles;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;

/**
 * The options that set a run's results: {@code --config FILE} and one option {@code --key} per
 * {@link Setting}, made from its declaration by {@link #addSettingOptions}. Precedence, lowest
 * first: the built-in defaults, then {@code --config FILE}, then options given on the command
 * line ({@link RunConfig#layered}). Help shows the built-in defaults.
 */
public final class SettingsOptions {
    @CommandLine.Spec(CommandLine.Spec.Target.MIXEE)
    private CommandSpec mixee;

    @CommandLine.Mixin
    ConfigOption config;

    /** Supplies help's defaults from the built-in settings. */
    static final class Defaults implements CommandLine.IDefaultValueProvider {
        @Override
        public String defaultValue(CommandLine.Model.ArgSpec argSpec) {
            if (argSpec instanceof CommandLine.Model.OptionSpec option) {
                return Setting.ofKey(option.longestName().replaceFirst("^--", "")).map(Setting::defaultText)
                        .orElse(null);
            }
            return null;
        }
    }

    /** The config file given with --config, if any. */
    public Optional<Path> configFile() {
        return config.file();
    }

    /** Whether {@code setting}'s option was given on the command line. */
    public boolean given(Setting<?> setting) {
        return mixee.commandLine().getParseResult().hasMatchedOption(option(setting));
    }

    /**
     * Refuses, as a usage error, what {@code --resume} cannot take: the options of this mixin
     * (a resumed run keeps its own settings) and {@code others}, the other conflicting options
     * given (such as "--out").
     */
    public void refuseWithResume(List<String> others) {
        refuseWithRun("--resume continues", others);
    }

    /**
     * Refuses settings options next to a run folder whose own settings are used; {@code doing}
     * says what is done with it, e.g. "a run folder DIR is shown".
     */
    public void refuseWithRun(String doing, List<String> others) {
        List<String> conflicting = new ArrayList<>();
        for (Setting<?> setting : Setting.values()) {
            if (given(setting)) {
                conflicting.add(option(setting));
            }
        }
        configFile().ifPresent(file -> conflicting.add("--config"));
        conflicting.addAll(others);
        if (!conflicting.isEmpty()) {
            throw new CommandLine.ParameterException(mixee.commandLine(), doing + " with the run's own "
                    + "settings and folder; it cannot be combined with " + String.join(", ", conflicting));
        }
    }

    /** The run config: {@code base}, overridden by --config, overridden by the options given. */
    public RunConfig resolve(SettingValues base) throws InputFileException, InvalidSettingException {
        return RunConfig.layered(base, configFile().stream().toList(), explicitOptions());
    }

    /** Adds to {@code reads} what these options read: the --config file and the body file it or --body names. */
    public ReadFiles addReadsTo(ReadFiles reads) {
        configFile().ifPresent(reads::settings);
        return reads.values(explicitOptions());
    }

    private SettingValues explicitOptions() {
        SettingValues values = SettingValues.empty();
        CommandLine.ParseResult parsed = mixee.commandLine().getParseResult();
        for (Setting<?> setting : Setting.values()) {
            if (given(setting)) {
                Object value = parsed.matchedOptionValue(option(setting), null);
                values = values.with(setting, String.valueOf(value), option(setting));
            }
        }
        return values;
    }

    private static String option(Setting<?> setting) {
        return "--" + setting.key();
    }

    /**
     * Gives every command of {@code root} that mixes these options in an option per setting,
     * from the setting's declaration, and help's defaults from {@link Defaults} unless the
     * command has its own provider. Options are typed as before they were declared once
     * (whole numbers, decimals), so that picocli's own messages for a malformed number stay.
     */
    static void addSettingOptions(CommandLine root) {
        for (CommandLine command : root.getSubcommands().values()) {
            CommandSpec spec = command.getCommandSpec();
            boolean mixesThese = spec.mixins().values().stream().anyMatch(m -> m.userObject() instanceof SettingsOptions);
            if (mixesThese && spec.findOption(option(Setting.values().get(0))) == null) {
                if (spec.defaultValueProvider() == null) {
                    spec.defaultValueProvider(new Defaults());
                }
                for (Setting.Group group : Setting.Group.values()) {
                    CommandLine.Model.ArgGroupSpec.Builder section = CommandLine.Model.ArgGroupSpec.builder()
                            .heading("%nSettings: " + group.title() + ":%n")
                            .exclusive(false).validate(false).multiplicity("0..1");
                    for (Setting<?> setting : Setting.values()) {
                        if (setting.group() == group) {
                            section.addArg(CommandLine.Model.OptionSpec.builder(option(setting))
                                    .paramLabel(setting.paramLabel())
                                    .type(setting.type().optionType())
                                    .description(setting.help() + " Allowed: " + setting.type().range()
                                            + " (default: ${DEFAULT-VALUE}).")
                                    .build());
                        }
                    }
                    spec.addArgGroup(section.build());
                }
            }
            addSettingOptions(command);
        }
    }
}
