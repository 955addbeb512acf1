package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The window's scale on a HiDPI screen, chosen before the toolkit starts: Java on Linux
 * scales by {@code GDK_SCALE} when it is set, but a desktop that says its resolution only as
 * {@code Xft.dpi} (in the X resources, as GNOME and xrdb set it) would get a tiny window. So
 * unless {@code GDK_SCALE} or {@code -Dsun.java2d.uiScale} already says, the scale is Xft.dpi
 * over 96, rounded to a whole number (what Java scales X11 windows by). Thread-safe.
 */
public final class DisplayScale {
    /** The property Java 2D reads its scale from, once, when the graphics environment starts. */
    public static final String PROPERTY = "sun.java2d.uiScale";
    /** The resolution Java draws at scale 1. */
    static final double BASE_DPI = 96;
    private static final Pattern XFT_DPI = Pattern.compile("Xft\\.dpi:(?:\\\\t|\\s)*([0-9]+(?:\\.[0-9]+)?)");

    private DisplayScale() {
    }

    /** Sets the scale from Xft.dpi, unless the user or the desktop set one already; call before any window. */
    public static void chooseBeforeTheToolkit() {
        if (System.getProperty(PROPERTY) != null || System.getenv("GDK_SCALE") != null) {
            return;
        }
        xResources().flatMap(DisplayScale::scaleFor).ifPresent(scale -> System.setProperty(PROPERTY, scale));
    }

    /** The scale that the X resources {@code resources} ask for through Xft.dpi, if above 1. */
    static Optional<String> scaleFor(String resources) {
        Matcher matcher = XFT_DPI.matcher(resources);
        if (!matcher.find()) {
            return Optional.empty();
        }
        double dpi = Double.parseDouble(matcher.group(1));
        // 144 dpi (1.5) stays 1, 168 and up is 2: Java scales X11 windows by whole numbers.
        long scale = Math.max(1, (long) Math.floor(dpi / BASE_DPI + 0.25));
        return scale > 1 ? Optional.of(Long.toString(scale)) : Optional.empty();
    }

    /** The root window's X resources, as {@code xprop} prints them; empty if it cannot be asked. */
    private static Optional<String> xResources() {
        try {
            Process xprop = new ProcessBuilder("xprop", "-root", "RESOURCE_MANAGER")
                    .redirectError(ProcessBuilder.Redirect.DISCARD).start();
            byte[] out = xprop.getInputStream().readAllBytes();
            // A bound for a hung X connection, not a measurement.
            if (!xprop.waitFor(2, TimeUnit.SECONDS) || xprop.exitValue() != 0) {
                xprop.destroy();
                return Optional.empty();
            }
            return Optional.of(new String(out, StandardCharsets.UTF_8));
        } catch (IOException e) {
            return Optional.empty();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return Optional.empty();
        }
    }
}
