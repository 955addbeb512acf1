package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The window's scale on a high-density screen, chosen before the toolkit starts and so once
 * per JVM: a program of its own ({@link WindowScenarios#main}) on a private display whose X
 * resources say 192 dpi.
 */
class HiDpiWindowTest {
    @TempDir
    Path temp;

    @Test
    void onAScreenOf192DpiTheWindowScalesTwiceWithNothingSet() throws Exception {
        scenarioWith("Xft.dpi:\t192\nXft.antialias:\t1\n", "2");
    }

    /** Runs the scenario in its own process (working in {@code temp}) with the display's X resources {@code resources}. */
    private void scenarioWith(String resources, String... args) throws Exception {
        try (VirtualDisplay display = VirtualDisplay.open()) {
            // Xvfb forgets the resources when its last client leaves: one stays connected till the end.
            Process holder = setResources(display, resources);
            try {
                display.runProgram(temp, Map.of(), Duration.ofMinutes(5), WindowScenarios.class, args);
            } finally {
                holder.destroy();
            }
        }
    }

    /**
     * Sets the X resources of {@code display} to {@code resources}, and returns the client that
     * keeps them there (a display without clients resets); skips the test without xprop.
     */
    private static Process setResources(VirtualDisplay display, String resources) throws Exception {
        Process holder;
        try {
            ProcessBuilder spy = new ProcessBuilder("xprop", "-root", "-spy", "RESOURCE_MANAGER")
                    .redirectErrorStream(true);
            spy.environment().put("DISPLAY", display.name());
            holder = spy.start();
            // Its first line comes once it is connected.
            new java.io.BufferedReader(new java.io.InputStreamReader(holder.getInputStream(), StandardCharsets.UTF_8))
                    .readLine();
        } catch (IOException e) {
            throw VirtualDisplay.unavailable("xprop (x11-utils) is needed to set the display's resources: "
                    + e.getMessage(), System.getenv());
        }
        ProcessBuilder set = new ProcessBuilder("xprop", "-root", "-f", "RESOURCE_MANAGER", "8s", "-set",
                "RESOURCE_MANAGER", resources).inheritIO();
        set.environment().put("DISPLAY", display.name());
        Process xprop = set.start();
        assertThat(xprop.waitFor(30, TimeUnit.SECONDS) && xprop.exitValue() == 0).as("xprop set the resources").isTrue();
        return holder;
    }

}
