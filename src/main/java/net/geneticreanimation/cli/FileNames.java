package net.geneticreanimation.cli;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import picocli.CommandLine;

/**
 * File and folder arguments read so that a name the system cannot hold is one plain line: under
 * a locale without UTF-8 ({@code LANG=C}), Java cannot turn a name with non-ASCII letters into a
 * path, and its own message ("Malformed input or input contains unmappable characters") says
 * nothing of the locale. Stateless.
 */
final class FileNames {
    private FileNames() {
    }

    /** Registers the converter on {@code commandLine} and every subcommand it has. */
    static void install(CommandLine commandLine) {
        commandLine.registerConverter(Path.class, FileNames::path);
    }

    private static Path path(String text) {
        try {
            return Path.of(text);
        } catch (InvalidPathException e) {
            throw new CommandLine.TypeConversionException("'" + text.replaceAll("[^\\x20-\\x7e]", "?") + "' cannot"
                    + " be a file name here: the system's character set (" + System.getProperty("sun.jnu.encoding")
                    + ", from LANG or LC_ALL) cannot hold one of its characters; use a UTF-8 locale, e.g."
                    + " LANG=C.UTF-8");
        }
    }
}
