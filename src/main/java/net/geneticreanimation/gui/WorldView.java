package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import javax.swing.JComponent;

/**
 * The world on screen: the current {@link ReplayFrame}, drawn by {@link WorldPainter}.
 * Confined to the Event Dispatch Thread.
 */
final class WorldView extends JComponent {
    private final WorldPainter painter = new WorldPainter(WorldPainter.ORIGINAL_VIEW_HEIGHT_PX, true);
    private static final String[] HINT = {"Press F5 to evolve worms with the settings on the left,",
            "or Ctrl+O to replay a saved genome (try recordings/tumbler/best.txt)."};
    private ReplayFrame frame;

    WorldView() {
        setPreferredSize(new Dimension(800, 250));
        setMinimumSize(new Dimension(320, 100));
        setOpaque(true);
        // Focus here, not in a settings field, lets the one-key replay shortcuts work.
        setFocusable(true);
        addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
            }
        });
    }

    void show(ReplayFrame next) {
        frame = next;
        repaint();
    }

    ReplayFrame frame() {
        return frame;
    }

    @Override
    protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g;
        painter.paint(g2, getWidth(), getHeight(), frame);
        if (frame == null) {
            // What a newcomer sees first: how to get a worm onto this empty stage.
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g2.setColor(WorldPainter.TEXT);
            g2.setFont(getFont().deriveFont(Font.PLAIN, 15f));
            FontMetrics metrics = g2.getFontMetrics();
            int y = getHeight() / 3;
            for (String line : HINT) {
                g2.drawString(line, (getWidth() - metrics.stringWidth(line)) / 2, y);
                y += metrics.getHeight();
            }
        }
    }
}
