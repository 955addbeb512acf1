package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import javax.swing.JComponent;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.render.BodySheet;
import net.geneticreanimation.render.Palette;

/**
 * A small drawing of the body chosen in the settings, before any run: its parts at rest and
 * its joints, with its name and size, or a word when the body field names none that can be
 * read. Confined to the Event Dispatch Thread.
 */
final class BodyPreview extends JComponent {
    private BodyDefinition body;
    private String caption = " ";

    BodyPreview() {
        setName("body preview");
        setPreferredSize(new Dimension(180, 44));
        // A grid bag short of room lays out minimum sizes: the preview keeps its height.
        setMinimumSize(new Dimension(120, 44));
    }

    /** Shows {@code shown} (null: none can be read from {@code text}). */
    void show(BodyDefinition shown, String text) {
        body = shown;
        caption = shown == null ? "no body can be read from '" + (text.length() > 30 ? text.substring(0, 30) + "..." : text) + "'"
                : shown.name() + ": " + shown.partCount() + " parts, " + shown.jointCount() + " joints";
        setToolTipText(caption);
        repaint();
    }

    /** What the preview says under the drawing. */
    String caption() {
        return caption;
    }

    @Override
    protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setColor(Palette.BACKGROUND);
            g2.fillRect(0, 0, getWidth(), getHeight());
            int textHeight = g2.getFontMetrics().getHeight();
            if (body != null) {
                BodySheet.drawFitted(g2, body, 4, 3, getWidth() - 8, getHeight() - textHeight - 6);
            }
            g2.setColor(Palette.LABEL);
            g2.drawString(caption, 4, getHeight() - g2.getFontMetrics().getDescent() - 1);
        } finally {
            g2.dispose();
        }
    }
}
