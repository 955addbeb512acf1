package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import javax.swing.JComponent;
import javax.swing.UIManager;

/**
 * The replay's step counter. It changes 60 times a second, so unlike a label it only
 * repaints: a label's new text would lay out the whole window again every frame. Confined
 * to the Event Dispatch Thread.
 */
final class StepCounter extends JComponent {
    private static final String WIDEST = "step 0000000 / 0000000";
    private String text = "no replay yet";

    StepCounter() {
        setFont(UIManager.getFont("Label.font"));
        FontMetrics metrics = getFontMetrics(getFont());
        Dimension size = new Dimension(metrics.stringWidth(WIDEST), metrics.getHeight());
        setPreferredSize(size);
        setMinimumSize(size);
    }

    void show(int step, int lifespan) {
        text = "step " + step + " / " + lifespan;
        repaint();
    }

    void showNone() {
        text = "no replay yet";
        repaint();
    }

    String text() {
        return text;
    }

    @Override
    protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g;
        g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g2.setColor(UIManager.getColor("Label.foreground"));
        g2.setFont(getFont());
        FontMetrics metrics = g2.getFontMetrics();
        g2.drawString(text, 0, (getHeight() - metrics.getHeight()) / 2 + metrics.getAscent());
    }
}
