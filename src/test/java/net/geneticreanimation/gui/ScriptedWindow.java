package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import net.geneticreanimation.testing.GeneticReanimation;

/**
 * The program run in a JVM of its own on a display, with arguments that make its window end by
 * itself ({@code --exit-when-done}, {@code --screenshot}): its exit code, its output (out and err
 * together) in a file. A window that does not end within the bound fails the test.
 */
final class ScriptedWindow {
    /** A bound for a hung window (a modal dialog nobody can close), not a measurement. */
    private static final long BOUND_MINUTES = 3;

    private ScriptedWindow() {
    }

    /** Runs the program with {@code args} on a display of its own, its output into {@code log}: the exit code. */
    static int run(Path log, String... args) throws Exception {
        try (VirtualDisplay display = VirtualDisplay.open()) {
            return run(display, log, args);
        }
    }

    /** Runs the program with {@code args} on {@code display}, its output into {@code log}: the exit code. */
    static int run(VirtualDisplay display, Path log, String... args) throws Exception {
        ProcessBuilder builder = new ProcessBuilder(GeneticReanimation.javaCommand(args))
                .redirectErrorStream(true).redirectOutput(log.toFile());
        builder.environment().put("DISPLAY", display.name());
        Process gui = builder.start();
        boolean ended = gui.waitFor(BOUND_MINUTES, TimeUnit.MINUTES);
        if (!ended) {
            gui.destroyForcibly();
        }
        assertThat(ended).as("the window closed by itself").isTrue();
        return gui.exitValue();
    }
}
