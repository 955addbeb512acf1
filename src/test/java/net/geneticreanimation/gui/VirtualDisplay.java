package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Assumptions;

/**
 * The X display a window test draws on: the one in {@code DISPLAY} if set, else a private
 * Xvfb server started for the test. With neither, the test is skipped with a message naming
 * what is missing, except on CI ({@code CI=true}), where it fails: CI installs Xvfb (as
 * {@code scripts/test.sh} does), so a missing display there is a broken set-up that a skip would
 * hide. Closing stops a server it started. Not thread-safe: one test uses it.
 */
final class VirtualDisplay implements AutoCloseable {
    private final String name;
    private final Process server;

    private VirtualDisplay(String name, Process server) {
        this.name = name;
        this.server = server;
    }

    static VirtualDisplay open() throws IOException {
        String existing = System.getenv("DISPLAY");
        if (existing != null && !existing.isBlank()) {
            return new VirtualDisplay(existing, null);
        }
        Process server;
        try {
            // -displayfd: the server picks a free display and prints its number once it accepts clients.
            server = new ProcessBuilder("Xvfb", "-displayfd", "1", "-screen", "0", "1280x1024x24", "-nolisten", "tcp")
                    .redirectError(ProcessBuilder.Redirect.DISCARD).start();
        } catch (IOException e) {
            throw unavailable("no DISPLAY is set and Xvfb cannot be started (install the xvfb package, as"
                    + " scripts/test.sh does): " + e.getMessage(), System.getenv());
        }
        BufferedReader out = new BufferedReader(new InputStreamReader(server.getInputStream(), StandardCharsets.US_ASCII));
        String number = out.readLine();
        if (number == null || !number.strip().matches("\\d+")) {
            server.destroy();
            throw new IOException("Xvfb did not report a display number (got " + number + ")");
        }
        return new VirtualDisplay(":" + number.strip(), server);
    }

    /**
     * Skips the window test for want of {@code what} (a part of the display it needs), or fails it
     * when {@code environment} says this is CI ({@code CI=true}). Never returns normally; the
     * result is for {@code throw}, so that the compiler sees the caller end.
     */
    static RuntimeException unavailable(String what, Map<String, String> environment) {
        if ("true".equalsIgnoreCase(environment.get("CI"))) {
            Assertions.fail("window test failed: CI=true, and on CI every window test must run, but " + what);
        }
        Assumptions.abort("window test skipped: " + what);
        throw new IllegalStateException("abort returned");
    }

    /** The value for {@code DISPLAY}. */
    String name() {
        return name;
    }

    /**
     * Runs {@code main} with {@code args} as a program of its own on this display, working in
     * {@code folder}, with no desktop scale set (GDK_SCALE, J2D_UISCALE) but what {@code
     * environment} adds: for a scenario that needs a fresh JVM, such as the scale chosen once per
     * JVM. The program must end within {@code patience} (a bound for a hung window, not a
     * measurement), exit 0 and print {@code PASS}; what it printed is returned.
     */
    String runProgram(Path folder, Map<String, String> environment, Duration patience, Class<?> main, String... args)
            throws IOException, InterruptedException {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), main.getName()));
        command.addAll(List.of(args));
        Path log = folder.resolve("program.txt");
        ProcessBuilder builder = new ProcessBuilder(command).directory(folder.toFile()).redirectErrorStream(true)
                .redirectOutput(log.toFile());
        builder.environment().put("DISPLAY", name);
        builder.environment().remove("GDK_SCALE");
        builder.environment().remove("J2D_UISCALE");
        builder.environment().putAll(environment);
        Process process = builder.start();
        assertThat(process.waitFor(patience.toMillis(), TimeUnit.MILLISECONDS)).as("the program ended").isTrue();
        String output = Files.readString(log, StandardCharsets.UTF_8);
        assertThat(process.exitValue()).as(output).isZero();
        assertThat(output).contains("PASS");
        return output;
    }

    @Override
    public void close() throws InterruptedException {
        if (server != null) {
            server.destroy();
            server.waitFor();
        }
    }
}
