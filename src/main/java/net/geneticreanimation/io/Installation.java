package net.geneticreanimation.io;

import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * How this copy of the program is installed, and so where it keeps things: started from the
 * jar (in a checkout, as developers and scripts do), new runs go under {@code runs/} in the
 * working folder and the shipped examples are the checkout's; installed by a package, whose
 * launcher says so (the {@code jpackage.app-path} property every jpackage launcher sets), new
 * runs go into a folder of the user's, since the installation folder is not writable, and the
 * examples are the ones installed with it (the {@code genetic-reanimation.examples} property
 * its launcher sets, see {@code scripts/package.sh}). Paths only: nothing here affects results.
 *
 * @param launcher the installed launcher that started the program, if it was
 * @param runs     the folder new runs go under when no folder is named
 * @param examples the folder holding the shipped {@code recordings/}, {@code config/} and {@code reference/}, if found
 * @param jar      the jar the program's classes were loaded from, if they were (not from a folder of classes):
 *                 found here once, for every command that says how to start the program again
 *
 * <p>Immutable, thread-safe.
 */
public record Installation(Optional<Path> launcher, Path runs, Optional<Path> examples, Optional<Path> jar) {
    /** Set by every jpackage launcher to the launcher's own path. */
    public static final String LAUNCHER_PROPERTY = "jpackage.app-path";
    /** Set by this program's launcher (scripts/package.sh) to the folder its examples are installed in. */
    public static final String EXAMPLES_PROPERTY = "genetic-reanimation.examples";
    /** The folder name the installed program keeps its user's files under. */
    private static final String FOLDER = "genetic-reanimation";
    private static final Installation CURRENT = of(System.getProperties(), System.getenv(), codeLocation());

    /** This process's installation. */
    public static Installation current() {
        return CURRENT;
    }

    /**
     * The installation described by the JVM's {@code properties} and {@code environment}, for a
     * program whose classes were loaded from {@code code} (a jar or a folder), if known.
     */
    public static Installation of(Map<?, ?> properties, Map<String, String> environment, Optional<Path> code) {
        Optional<Path> launcher = value(properties, LAUNCHER_PROPERTY).map(Path::of);
        Optional<Path> jar = code.filter(path -> path.getFileName() != null
                && path.getFileName().toString().endsWith(".jar"));
        if (launcher.isEmpty()) {
            // A checkout: target/genetic-reanimation.jar (or target/classes), its examples beside target/.
            Optional<Path> checkout = code.map(Path::toAbsolutePath).map(Path::getParent).map(Path::getParent)
                    .filter(folder -> Files.isDirectory(folder.resolve("recordings")));
            return new Installation(Optional.empty(), Path.of("runs"), checkout, jar);
        }
        Path home = Path.of(value(properties, "user.home").orElse("."));
        String os = value(properties, "os.name").orElse("").toLowerCase(Locale.ROOT);
        return new Installation(launcher, userData(os, home, environment).resolve("runs"),
                value(properties, EXAMPLES_PROPERTY).map(Path::of), jar);
    }

    /**
     * The folder of the user's creature cards, beside the runs folder: the window saves cards
     * there and its gallery shows them ({@code cards/} in a checkout's working folder, else in
     * the user's data folder).
     */
    public Path cards() {
        return runs.resolveSibling("cards");
    }

    /** Where each system keeps an application's files of a user's. */
    private static Path userData(String os, Path home, Map<String, String> environment) {
        if (os.startsWith("windows")) {
            return Optional.ofNullable(environment.get("LOCALAPPDATA")).filter(v -> !v.isBlank()).map(Path::of)
                    .orElse(home.resolve("AppData").resolve("Local")).resolve("Genetic Reanimation");
        }
        if (os.startsWith("mac")) {
            return home.resolve("Library").resolve("Application Support").resolve("Genetic Reanimation");
        }
        // The XDG base directory specification: $XDG_DATA_HOME, else $HOME/.local/share (HOME,
        // not Java's user.home, which is the password file's); a relative value is to be ignored.
        Path xdgHome = absolute(environment.get("HOME")).orElse(home);
        return absolute(environment.get("XDG_DATA_HOME")).orElse(xdgHome.resolve(".local").resolve("share"))
                .resolve(FOLDER);
    }

    private static Optional<Path> absolute(String path) {
        return Optional.ofNullable(path).filter(p -> !p.isBlank()).map(Path::of).filter(Path::isAbsolute);
    }

    private static Optional<String> value(Map<?, ?> properties, String key) {
        return Optional.ofNullable(properties.get(key)).map(Object::toString).filter(v -> !v.isBlank());
    }

    /** The jar or folder this class was loaded from. */
    private static Optional<Path> codeLocation() {
        try {
            return Optional.of(Path.of(Installation.class.getProtectionDomain().getCodeSource().getLocation().toURI()));
        } catch (URISyntaxException | RuntimeException e) {
            // No readable code source (an unusual class loader): no checkout to look in.
            return Optional.empty();
        }
    }
}
