package net.geneticreanimation.cli;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import net.geneticreanimation.io.Installation;

/**
 * How the user runs this program, for the commands it prints (how to replay, how to resume):
 * {@code java -jar target/genetic-reanimation.jar} when it was started from the jar; installed,
 * its name when the PATH finds this very launcher, else the launcher's path; else its name.
 * Thread-safe.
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
        Optional<Path> launcher = Installation.current().launcher();
        if (launcher.isPresent()) {
            return GenerationReport.shellWord(launcher.get().toAbsolutePath().toString());
        }
        String javaCommand = GenerationReport.shellWord(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        Optional<Path> jar = Installation.current().jar();
        if (jar.isPresent()) {
            return javaCommand + " -jar " + GenerationReport.shellWord(jar.get().toAbsolutePath().toString());
        }
        // Not started from the jar: the class path says where the program is.
        StringBuilder classPath = new StringBuilder();
        for (String entry : System.getProperty("java.class.path").split(File.pathSeparator)) {
            classPath.append(classPath.length() == 0 ? "" : File.pathSeparator)
                    .append(Path.of(entry).toAbsolutePath());
        }
        return javaCommand + " -cp " + GenerationReport.shellWord(classPath.toString()) + " " + Main.class.getName();
    }

    private static String find() {
        Optional<Path> launcher = Installation.current().launcher();
        if (launcher.isPresent()) {
            return onPath(launcher.get()) ? launcher.get().getFileName().toString()
                    : GenerationReport.shellWord(launcher.get().toAbsolutePath().toString());
        }
        Optional<Path> jar = Installation.current().jar();
        if (jar.isPresent()) {
            Path location = jar.get().toAbsolutePath();
            Path here = Path.of("").toAbsolutePath();
            Path shown = location.startsWith(here) ? here.relativize(location) : location;
            return "java -jar " + GenerationReport.shellWord(shown.toString());
        }
        return "genetic-reanimation";
    }

    /** Whether the PATH finds {@code launcher} by its name (as the package's link in /usr/bin makes it). */
    private static boolean onPath(Path launcher) {
        String path = System.getenv("PATH");
        if (path == null || launcher.getFileName() == null) {
            return false;
        }
        for (String folder : path.split(File.pathSeparator)) {
            if (folder.isEmpty()) {
                continue;
            }
            try {
                Path found = Path.of(folder).resolve(launcher.getFileName());
                if (Files.isExecutable(found)) {
                    // The first found is what the shell runs: it must be this launcher, else the name means another program.
                    return found.toRealPath().equals(launcher.toRealPath());
                }
            } catch (IOException | RuntimeException e) {
                // An unreadable or invalid PATH entry: the shell skips it too.
            }
        }
        return false;
    }
}
