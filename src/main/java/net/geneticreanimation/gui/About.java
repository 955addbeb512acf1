package net.geneticreanimation.gui;

import java.awt.Component;
import java.awt.GraphicsConfiguration;
import java.util.Locale;
import javax.swing.ImageIcon;
import javax.swing.JOptionPane;
import net.geneticreanimation.io.Installation;
import net.geneticreanimation.render.WormIcon;

/**
 * Help &gt; About: the program's name and version, where new runs go and the examples are, and
 * the scale the window is drawn at (the desktop's, on a HiDPI screen). Confined to the Event
 * Dispatch Thread.
 */
final class About {
    private About() {
    }

    /** What the dialog says, for a display scaled by {@code scale} (1 on a screen of ordinary density). */
    static String text(String version, Installation installation, double scale) {
        return "Genetic Reanimation " + version + "\n"
                + "A 2D worm learns to move: a Hopfield-style brain evolved by a genetic algorithm, simulated with jbox2d.\n\n"
                + "New runs go under: " + installation.runs().toAbsolutePath() + "\n"
                + "Examples: " + installation.examples().map(folder -> folder.toAbsolutePath().toString())
                        .orElse("not installed") + " (the examples command lists them)\n"
                + String.format(Locale.ROOT, "Display scale: %.0f %%", 100 * scale) + "\n"
                + "Licence: MIT";
    }

    static void show(Component parent, String version) {
        GraphicsConfiguration screen = parent.getGraphicsConfiguration();
        double scale = screen == null ? 1 : screen.getDefaultTransform().getScaleX();
        JOptionPane.showMessageDialog(parent, FileDialogs.wrap(text(version, Installation.current(), scale)),
                "About Genetic Reanimation", JOptionPane.INFORMATION_MESSAGE, new ImageIcon(WormIcon.draw(64)));
    }
}
