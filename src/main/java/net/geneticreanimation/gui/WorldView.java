package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import javax.swing.JComponent;

/**
 * The world on screen: the current {@link ReplayFrame}, drawn by {@link WorldPainter}.
 * Confined to the Event Dispatch Thread.
 */
final class WorldView extends JComponent {
    private final WorldPainter painter = new WorldPainter();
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
        painter.paint((Graphics2D) g, getWidth(), getHeight(), frame);
    }
}
