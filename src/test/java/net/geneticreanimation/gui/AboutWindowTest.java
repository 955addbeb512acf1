package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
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
        List<String> command = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), AboutScenario.class.getName(), percent);
        Path log = temp.resolve("scenario.txt");
        try (VirtualDisplay display = VirtualDisplay.open()) {
            ProcessBuilder builder = new ProcessBuilder(command).directory(temp.toFile()).redirectErrorStream(true)
                    .redirectOutput(log.toFile());
            builder.environment().put("DISPLAY", display.name());
            builder.environment().remove("GDK_SCALE");
            builder.environment().remove("J2D_UISCALE");
            if (!gdkScale.isEmpty()) {
                builder.environment().put("GDK_SCALE", gdkScale);
            }
            Process process = builder.start();
            // A bound for a hung window, not a measurement.
            assertThat(process.waitFor(3, TimeUnit.MINUTES)).as("the scenario ended").isTrue();
            String output = Files.readString(log, StandardCharsets.UTF_8);
            assertThat(process.exitValue()).as(output).isZero();
            assertThat(output).contains("PASS");
        }
    }
}
