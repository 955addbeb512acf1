package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.function.IntConsumer;
import javax.swing.JComponent;
import javax.swing.Scrollable;
import net.geneticreanimation.render.PopulationPainter;

/**
 * The thumbnails of a generation, fittest first, as wide as the scroll pane shows them; each
 * paint draws only the thumbnails in sight. A click tells the rank clicked. Confined to the Event Dispatch Thread.
 */
final class PopulationGrid extends JComponent implements Scrollable {
    private PopulationRows rows;
    private int marked = -1;

    PopulationGrid(IntConsumer onRank) {
        setName("population grid");
        addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                if (rows != null) {
                    int rank = PopulationPainter.cellAt(e.getX(), e.getY(), rows.size(), getWidth());
                    if (rank >= 0) {
                        onRank.accept(rank);
                    }
                }
            }
        });
    }

    /** Shows {@code next} (null: nothing), rank {@code mark} outlined (-1: none). */
    void show(PopulationRows next, int mark) {
        if (next != rows || mark != marked) {
            rows = next;
            marked = mark;
            revalidate();
            repaint();
        }
    }

    /** Draws the whole grid {@code width} px wide into a new image, as the view does: what is measured. */
    static BufferedImage draw(PopulationRows rows, int width, int marked) {
        BufferedImage image = new BufferedImage(Math.max(1, width),
                Math.max(1, PopulationPainter.gridHeight(rows.size(), width)), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            PopulationPainter.paintGrid(g, width, rows.cells(), marked);
        } finally {
            g.dispose();
        }
        return image;
    }

    @Override
    protected void paintComponent(Graphics g) {
        if (rows == null) {
            g.setColor(net.geneticreanimation.render.Palette.BACKGROUND);
            g.fillRect(0, 0, getWidth(), getHeight());
            return;
        }
        PopulationPainter.paintGrid((Graphics2D) g, getWidth(), rows.cells(), marked);
    }

    @Override
    public Dimension getPreferredSize() {
        int width = getParent() == null ? 300 : Math.max(PopulationPainter.CELL_WIDTH, getParent().getWidth());
        return new Dimension(width, rows == null ? 0 : PopulationPainter.gridHeight(rows.size(), width));
    }

    @Override
    public Dimension getPreferredScrollableViewportSize() {
        return new Dimension(300, 200);
    }

    @Override
    public int getScrollableUnitIncrement(Rectangle visible, int orientation, int direction) {
        return PopulationPainter.CELL_HEIGHT / 2;
    }

    @Override
    public int getScrollableBlockIncrement(Rectangle visible, int orientation, int direction) {
        return Math.max(PopulationPainter.CELL_HEIGHT, visible.height - PopulationPainter.CELL_HEIGHT);
    }

    @Override
    public boolean getScrollableTracksViewportWidth() {
        return true;
    }

    @Override
    public boolean getScrollableTracksViewportHeight() {
        return false;
    }
}
