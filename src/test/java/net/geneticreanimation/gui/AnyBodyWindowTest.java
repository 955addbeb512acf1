package net.geneticreanimation.gui;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The window on a run of a body of a file of its own, as {@link WindowInteractionTest} runs the
 * worm's: tagged {@code window}, on a display.
 */
@Tag("window")
class AnyBodyWindowTest {
    /** A torso, a head joined by muscles, a tail turned 0.5 rad joined by a servo; the head tracked. */
    static final String BODY = String.join("\n",
            "part torso 60 12 -250 150",
            "part head 20 10 -205 150",
            "part tail 30 8 -296 162 angle 0.5",
            "joint neck torso head -217.5 150 drive muscle",
            "joint hip torso tail -282 154 drive servo",
            "track head", "");

    @TempDir
    static Path shared;
    private static Path run;

    @BeforeAll
    static void evolveOnce() throws IOException {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started (install the xvfb"
                    + " package, as scripts/test.sh does)", System.getenv());
        }
        Path body = Files.writeString(shared.resolve("three.body"), BODY);
        run = SmallRuns.evolve("--body", body.toString(), "--seed", "3", "--population", "6", "--generations", "2",
                "--lifespan", "1500", "--threads", "1").into(shared.resolve("three"));
    }

    @AfterEach
    void closeTheWindows() throws Exception {
        WindowScenarios.closeAll();
    }

    @Test
    void theWorldTheSettingsAndTheBrainShowTheRunsBody() throws Exception {
        WindowScenarios.anyBodyRunIsShown(run);
    }
}
