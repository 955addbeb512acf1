package net.geneticreanimation.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import picocli.CommandLine.Option;

/**
 * {@code --config FILE}, for every command that reads settings: a settings file of
 * {@code key=value} lines in the form of {@code config/default.properties}, over the settings
 * the command starts from (the built-in defaults; for {@code replay}, the {@code run.properties}
 * beside the file).
 */
public final class ConfigOption {
    @Option(names = "--config", paramLabel = "FILE",
            description = "Settings file, key=value lines (the form of config/default.properties), overriding the "
                    + "settings the command starts from: the built-in defaults (replay: the run.properties beside the file).")
    Path file;

    /** The file given, if any. */
    Optional<Path> file() {
        return Optional.ofNullable(file);
    }

    /** The file given as a list of none or one, for {@code RunConfig.layered}. */
    List<Path> files() {
        return file().stream().toList();
    }
}
