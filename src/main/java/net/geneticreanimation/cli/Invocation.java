package net.geneticreanimation.cli;

import java.io.File;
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

    /**
     * A command that starts this program from any folder, on any machine that sees the same
     * files (a cluster's nodes): {@code java -jar /absolute/genetic-reanimation.jar}, or, when not
     * started from the jar, the same Java with the class path it was started with.
     */
    static String selfContained() {
        String javaCommand = GenerationReport.shellWord(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        try {
            Path location = Path.of(Main.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            if (location.getFileName() != null && location.getFileName().toString().endsWith(".jar")) {
                return javaCommand + " -jar " + GenerationReport.shellWord(location.toAbsolutePath().toString());
            }
        } catch (URISyntaxException | RuntimeException e) {
            // No readable code source: the class path says where the program is.
        }
        StringBuilder classPath = new StringBuilder();
        for (String entry : System.getProperty("java.class.path").split(File.pathSeparator)) {
            classPath.append(classPath.length() == 0 ? "" : File.pathSeparator)
                    .append(Path.of(entry).toAbsolutePath());
        }
        return javaCommand + " -cp " + GenerationReport.shellWord(classPath.toString()) + " " + Main.class.getName();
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
