package net.geneticreanimation.cli;

import java.net.URISyntaxException;
import java.nio.file.Path;

/**
 * How the user runs this program, for the commands it prints (how to replay, how to resume):
 * {@code java -jar target/genetic-reanimation.jar} when it was started from the jar, else its
 * name. Thread-safe.
 */
final class Invocation {
    private static final String COMMAND = find();

    private Invocation() {
    }

    static String command() {
        return COMMAND;
    }

    private static String find() {
        try {
            Path location = Path.of(Main.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            if (location.getFileName() != null && location.getFileName().toString().endsWith(".jar")) {
                Path here = Path.of("").toAbsolutePath();
                Path shown = location.startsWith(here) ? here.relativize(location) : location;
                return "java -jar " + GenerationReport.shellWord(shown.toString());
            }
        } catch (URISyntaxException | RuntimeException e) {
            // No readable code source (an unusual class loader): fall back to the program's name.
        }
        return "genetic-reanimation";
    }
}
