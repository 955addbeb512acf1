package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Rectangle2D;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.creature.BodyDefinition;

/**
 * A generation at a glance, from its recorded fitness and its genomes alone (nothing is
 * simulated): the histogram of its fitness, and a grid of a thumbnail per individual, sorted
 * fittest first, each its own body at rest (the body its genome makes when the body evolves)
 * under its rank and fitness, the one replayed outlined. Needs no display. Stateless and
 * thread-safe.
 */
public final class PopulationPainter {
    /** A thumbnail's size, px. */
    public static final int CELL_WIDTH = 84;
    public static final int CELL_HEIGHT = 52;
    private static final Font FONT = new Font(Font.SANS_SERIF, Font.PLAIN, 10);
    private static final Color BAR = new Color(120, 219, 80);
    private static final Color FAILED = new Color(150, 90, 90);

    /** One thumbnail: its body, its rank (0: the fittest), its fitness (NaN: failed). Immutable. */
    public record Cell(BodyDefinition body, int rank, double fitness) {
    }

    private PopulationPainter() {
    }

    /** How many thumbnails fit in a row {@code width} px wide (at least one). */
    public static int columns(int width) {
        return Math.max(1, width / CELL_WIDTH);
    }

    /** The grid's height for {@code cells} thumbnails in rows {@code width} px wide. */
    public static int gridHeight(int cells, int width) {
        return (cells + columns(width) - 1) / columns(width) * CELL_HEIGHT;
    }

    /** The position in {@code cells} (fittest first) of the thumbnail at ({@code x}, {@code y}), or -1. */
    public static int cellAt(int x, int y, int cells, int width) {
        int column = x / CELL_WIDTH;
        int k = y / CELL_HEIGHT * columns(width) + column;
        return x >= 0 && y >= 0 && column < columns(width) && k < cells ? k : -1;
    }

    /**
     * Paints {@code cells}, fittest first, in rows {@code width} px wide; {@code marked} (a
     * position, or -1) outlined. Only the cells within {@code g}'s clip are drawn, so a view
     * scrolled over a thousand draws only the few in sight.
     */
    public static void paintGrid(Graphics2D g, int width, List<Cell> cells, int marked) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g2.setFont(FONT);
            FontMetrics metrics = g2.getFontMetrics();
            int columns = columns(width);
            java.awt.Rectangle clip = g2.getClipBounds();
            if (clip == null) {
                clip = new java.awt.Rectangle(0, 0, width, gridHeight(cells.size(), width));
            }
            g2.setColor(Palette.BACKGROUND);
            g2.fillRect(clip.x, clip.y, clip.width, clip.height);
            int first = Math.max(0, clip.y / CELL_HEIGHT * columns);
            int last = Math.min(cells.size(), ((clip.y + clip.height) / CELL_HEIGHT + 1) * columns);
            for (int k = first; k < last; k++) {
                Cell cell = cells.get(k);
                int x = k % columns * CELL_WIDTH;
                int y = k / columns * CELL_HEIGHT;
                g2.setColor(Palette.PLOT_BACKGROUND);
                g2.fillRect(x + 1, y + 1, CELL_WIDTH - 2, CELL_HEIGHT - 2);
                BodySheet.drawFitted(g2, cell.body(), x + 4, y + 4, CELL_WIDTH - 8, CELL_HEIGHT - metrics.getHeight() - 8);
                g2.setColor(Double.isNaN(cell.fitness()) ? FAILED : Palette.LABEL);
                String label = (cell.rank() + 1) + ". " + (Double.isNaN(cell.fitness()) ? "broke"
                        : String.format(Locale.ROOT, "%.1f", cell.fitness()));
                g2.drawString(label, x + 4, y + CELL_HEIGHT - metrics.getDescent() - 3);
                if (k == marked) {
                    g2.setColor(WorldPainter.HIGHLIGHT);
                    g2.setStroke(new BasicStroke(2f));
                    g2.drawRect(x + 1, y + 1, CELL_WIDTH - 3, CELL_HEIGHT - 3);
                }
            }
        } finally {
            g2.dispose();
        }
    }

    /**
     * The histogram of {@code fitness} (NaN: a failed one, counted aside) in {@code bins} bars
     * over its range, the bar holding {@code marked} (NaN: none) in the highlight colour, with
     * its range and counts written.
     */
    public static void paintHistogram(Graphics2D g, int width, int height, double[] fitness, int bins,
                                      double marked) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g2.setFont(FONT);
            FontMetrics metrics = g2.getFontMetrics();
            g2.setColor(Palette.BACKGROUND);
            g2.fillRect(0, 0, width, height);
            Histogram histogram = Histogram.of(fitness, bins);
            int top = metrics.getHeight() + 2;
            int bottom = height - metrics.getHeight() - 2;
            double barWidth = (width - 8.0) / bins;
            int most = Math.max(1, histogram.most());
            int markedBin = Double.isNaN(marked) ? -1 : histogram.binOf(marked);
            for (int b = 0; b < bins; b++) {
                double h = (bottom - top) * histogram.counts()[b] / (double) most;
                g2.setColor(b == markedBin ? WorldPainter.HIGHLIGHT : BAR);
                g2.fill(new Rectangle2D.Double(4 + b * barWidth + 1, bottom - h, Math.max(1, barWidth - 2), h));
            }
            g2.setColor(Palette.GRID);
            g2.drawLine(4, bottom, width - 4, bottom);
            g2.setColor(Palette.LABEL);
            g2.drawString("fitness of " + histogram.finite() + (histogram.failed() > 0 ? ", " + histogram.failed()
                    + " broke" : "") + "; tallest bar " + histogram.most(), 4, metrics.getAscent());
            if (histogram.finite() > 0) {
                String low = String.format(Locale.ROOT, "%.1f", histogram.low());
                String high = String.format(Locale.ROOT, "%.1f", histogram.high());
                g2.drawString(low, 4, height - metrics.getDescent() - 1);
                g2.drawString(high, width - 4 - metrics.stringWidth(high), height - metrics.getDescent() - 1);
            }
        } finally {
            g2.dispose();
        }
    }
}
