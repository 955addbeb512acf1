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

    @TempDir
    static Path shared;
    private static Path run;
    private static Path evolving;

    @BeforeAll
    static void evolveOnce() throws IOException {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started (install the xvfb"
                    + " package, as scripts/test.sh does)", System.getenv());
        }
        Path body = Files.writeString(shared.resolve("three.body"), net.geneticreanimation.testing.TestBodies.THREE_PARTS);
        run = SmallRuns.run(SmallRuns.settings("body=" + body, "seed=3", "population=6", "generations=2",
                "lifespan=1500"), shared.resolve("three"));
        evolving = SmallRuns.run(SmallRuns.settings("body=" + body, "evolve-body=true", "seed=3", "population=6",
                "generations=2", "lifespan=1500"), shared.resolve("evolving"));
    }

    @AfterEach
    void closeTheWindows() throws Exception {
        WindowScenarios.closeAll();
    }

    @Test
    void theWorldTheSettingsAndTheBrainShowTheRunsBody() throws Exception {
        WindowScenarios.anyBodyRunIsShown(run);
    }

    /** A run that evolves the body: each individual its own, its genome's brain drawn from the weights alone. */
    @Test
    void aRunThatEvolvesTheBodyShowsAsWell() throws Exception {
        WindowScenarios.anyBodyRunIsShown(evolving);
    }
}
