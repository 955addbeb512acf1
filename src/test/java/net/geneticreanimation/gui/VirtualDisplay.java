package net.geneticreanimation.gui;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Assumptions;

/**
 * The X display a window test draws on: the one in {@code DISPLAY} if set, else a private
 * Xvfb server started for the test. With neither, the test is skipped with a message naming
 * what is missing ({@code scripts/test.sh} installs Xvfb, so CI runs every window test). Closing stops a server it started.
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
            // A machine without either cannot run window tests; CI installs Xvfb and runs them.
            Assumptions.abort("window test skipped: no DISPLAY is set and Xvfb cannot be started (install the xvfb"
                    + " package, as scripts/test.sh does): " + e.getMessage());
            throw e;
        }
        BufferedReader out = new BufferedReader(new InputStreamReader(server.getInputStream(), StandardCharsets.US_ASCII));
        String number = out.readLine();
        if (number == null || !number.strip().matches("\\d+")) {
            server.destroy();
            throw new IOException("Xvfb did not report a display number (got " + number + ")");
        }
        return new VirtualDisplay(":" + number.strip(), server);
    }

    /** The value for {@code DISPLAY}. */
    String name() {
        return name;
    }

    @Override
    public void close() throws InterruptedException {
        if (server != null) {
            server.destroy();
            server.waitFor();
        }
    }
}
