package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The real window's Help &gt; About on a real (virtual) X display, at the desktop's scale: the
 * dialog names the version and the scale Java took from {@code GDK_SCALE}, as a HiDPI desktop
 * sets it. Each case runs {@link AboutScenario} in a process of its own.
 */
class AboutWindowTest {
    @TempDir
    Path temp;

    @ParameterizedTest(name = "GDK_SCALE={0}")
    @CsvSource({"'', 100", "2, 200"})
    void helpAboutNamesTheVersionAndTheDesktopsScale(String gdkScale, String percent) throws Exception {
        try (VirtualDisplay display = VirtualDisplay.open()) {
            display.runProgram(temp, gdkScale.isEmpty() ? Map.of() : Map.of("GDK_SCALE", gdkScale),
                    Duration.ofMinutes(3), AboutScenario.class, percent);
        }
    }
}
