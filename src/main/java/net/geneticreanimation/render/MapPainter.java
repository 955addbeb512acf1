package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;
import java.util.Locale;
import java.util.Optional;

/**
 * A map of elites as a heat map: each cell of a {@link FitnessGrid} filled in the colour of its
 * fitness on one scale from the map's worst (dark blue) to its best (yellow), empty cells in
 * the plot's background, the axes named after their descriptors with their ranges, and the
 * colour scale beside it with its ends' fitness. The same geometry paints and picks
 * ({@link #cellAt}), so a click lands on the cell drawn under it. Needs no display. Stateless
 * and thread-safe.
 */
public final class MapPainter {
    /** Room for the caption above, the y axis's labels on the left, the x axis's below and the scale on the right. */
    static final int TOP = 22;
    static final int LEFT = 58;
    static final int BOTTOM = 38;
    static final int RIGHT = 84;
    private static final int SCALE_WIDTH = 14;
    private static final Font FONT = new Font(Font.SANS_SERIF, Font.PLAIN, 11);
    /** The colour scale's stops, worst first. */
    private static final Color[] SCALE = {new Color(48, 40, 110), new Color(45, 105, 170), new Color(40, 165, 160),
            new Color(120, 210, 85), new Color(245, 230, 60)};
    /** The outline of the cell picked: white over a dark line, seen on every colour of the scale. */
    public static final Color MARK = Color.WHITE;

    /** A cell of the map: its column along x and its row along y (0 at y's low end). Immutable. */
    public record Cell(int column, int row) {
        public Cell {
            if (column < 0 || row < 0) {
                throw new IllegalArgumentException("a cell is at a column and a row >= 0, was " + column + ", " + row);
            }
        }
    }

    private MapPainter() {
    }

    /** The colour of {@code fraction} of the way from the worst (0) to the best (1) fitness. */
    public static Color colourOf(double fraction) {
        double t = Math.max(0, Math.min(1, fraction)) * (SCALE.length - 1);
        int k = Math.min(SCALE.length - 2, (int) Math.floor(t));
        return Palette.mix(SCALE[k], SCALE[k + 1], t - k);
    }

    /** The colour of a filled cell of {@code grid} holding {@code fitness}: the best is 1, the worst 0 (one elite alone: 1). */
    public static Color colourOf(FitnessGrid grid, double fitness) {
        double best = grid.best();
        double worst = grid.worst();
        return colourOf(best > worst ? (fitness - worst) / (best - worst) : 1);
    }

    /** Where the cells are drawn in a picture {@code width} x {@code height} (empty when too small for any). */
    public static Rectangle plotArea(int width, int height) {
        return new Rectangle(LEFT, TOP, Math.max(0, width - LEFT - RIGHT), Math.max(0, height - TOP - BOTTOM));
    }

    /**
     * The frame the map and the behaviour scatter share: the picture's background, the plot's
     * and the labels' font (antialiased); its metrics.
     */
    static FontMetrics frame(Graphics2D g2, int width, int height, Rectangle plot) {
        g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g2.setFont(FONT);
        g2.setColor(Palette.BACKGROUND);
        g2.fillRect(0, 0, width, height);
        g2.setColor(Palette.PLOT_BACKGROUND);
        g2.fillRect(plot.x, plot.y, plot.width, plot.height);
        return g2.getFontMetrics();
    }

    /** The pixels of {@code cell} of {@code grid} in a picture {@code width} x {@code height}. */
    public static Rectangle cellBounds(FitnessGrid grid, int width, int height, Cell cell) {
        Rectangle plot = plotArea(width, height);
        int x0 = plot.x + edge(plot.width, grid.columns(), cell.column());
        int x1 = plot.x + edge(plot.width, grid.columns(), cell.column() + 1);
        // Row 0 at the bottom: y grows upwards.
        int y1 = plot.y + plot.height - edge(plot.height, grid.rows(), cell.row());
        int y0 = plot.y + plot.height - edge(plot.height, grid.rows(), cell.row() + 1);
        return new Rectangle(x0, y0, x1 - x0, y1 - y0);
    }

    /** The cell of {@code grid} drawn at ({@code x}, {@code y}) in a picture {@code width} x {@code height}, if any. */
    public static Optional<Cell> cellAt(FitnessGrid grid, int width, int height, int x, int y) {
        Rectangle plot = plotArea(width, height);
        if (!plot.contains(x, y)) {
            return Optional.empty();
        }
        int column = index(plot.width, grid.columns(), x - plot.x);
        int row = index(plot.height, grid.rows(), plot.y + plot.height - 1 - y);
        return Optional.of(new Cell(column, row));
    }

    /** The pixel where cell {@code k} of {@code cells} across {@code length} px begins. */
    private static int edge(int length, int cells, int k) {
        return (int) ((long) length * k / cells);
    }

    /** The cell of {@code cells} across {@code length} px that pixel {@code offset} is in. */
    private static int index(int length, int cells, int offset) {
        int k = (int) ((long) offset * cells / length);
        // The edges round down: step back while the cell found begins after the pixel.
        while (k > 0 && edge(length, cells, k) > offset) {
            k--;
        }
        while (k + 1 < cells && edge(length, cells, k + 1) <= offset) {
            k++;
        }
        return k;
    }

    /** {@code grid} as a picture {@code width} x {@code height}, with {@code caption} above it (null: none). */
    public static BufferedImage image(FitnessGrid grid, int width, int height, String caption) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            paint(g, width, height, grid, caption, null);
        } finally {
            g.dispose();
        }
        return image;
    }

    /**
     * Paints {@code grid} over {@code width} x {@code height}: {@code caption} above (null:
     * none), {@code marked} (null: none) outlined.
     */
    public static void paint(Graphics2D g, int width, int height, FitnessGrid grid, String caption, Cell marked) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            Rectangle plot = plotArea(width, height);
            FontMetrics metrics = frame(g2, width, height, plot);
            boolean gaps = plot.width / grid.columns() >= 8 && plot.height / grid.rows() >= 8;
            for (int row = 0; row < grid.rows(); row++) {
                for (int column = 0; column < grid.columns(); column++) {
                    double fitness = grid.at(column, row);
                    if (!Double.isNaN(fitness)) {
                        Rectangle cell = cellBounds(grid, width, height, new Cell(column, row));
                        g2.setColor(colourOf(grid, fitness));
                        // A cell's right and top pixel left for a gap when cells are large enough to show them.
                        g2.fillRect(cell.x, cell.y + (gaps ? 1 : 0), cell.width - (gaps ? 1 : 0),
                                cell.height - (gaps ? 1 : 0));
                    }
                }
            }
            g2.setColor(Palette.GRID);
            g2.drawRect(plot.x - 1, plot.y - 1, plot.width + 1, plot.height + 1);
            if (marked != null && marked.column() < grid.columns() && marked.row() < grid.rows()) {
                Rectangle cell = cellBounds(grid, width, height, marked);
                g2.setColor(Palette.BACKGROUND);
                g2.drawRect(cell.x + 1, cell.y + 1, Math.max(0, cell.width - 3), Math.max(0, cell.height - 3));
                g2.setColor(MARK);
                g2.setStroke(new BasicStroke(2f));
                g2.drawRect(cell.x - 1, cell.y - 1, cell.width + 1, cell.height + 1);
                g2.setStroke(new BasicStroke(1f));
            }
            axes(g2, metrics, plot, grid.x(), grid.columns(), grid.y(), grid.rows());
            scale(g2, metrics, plot, grid);
            if (caption != null) {
                g2.setColor(Palette.LABEL);
                g2.drawString(fit(metrics, caption, width - 8), 4, metrics.getAscent() + 3);
            }
        } finally {
            g2.dispose();
        }
    }

    /**
     * The axes' names and values, x below the plot, y rotated on its left: a value at each end
     * and, where there is room, at every few of the {@code xCells} (and {@code yCells}) cells'
     * edges, each with a tick.
     */
    static void axes(Graphics2D g2, FontMetrics metrics, Rectangle plot, DescriptorAxis x, int xCells,
                     DescriptorAxis y, int yCells) {
        g2.setColor(Palette.LABEL);
        int below = plot.y + plot.height + metrics.getAscent() + 3;
        int xStep = step(xCells, plot.width, 56);
        for (int k : edges(xCells, xStep)) {
            int px = plot.x + edge(plot.width, xCells, k);
            String text = x.label(x.low() + (x.high() - x.low()) * k / xCells);
            int w = metrics.stringWidth(text);
            int left = k == 0 ? px : k == xCells ? px - w : px - w / 2;
            g2.drawString(text, left, below);
            g2.drawLine(px, plot.y + plot.height, px, plot.y + plot.height + 2);
        }
        String xName = fit(metrics, x.name(), Math.max(0, plot.width));
        g2.drawString(xName, plot.x + (plot.width - metrics.stringWidth(xName)) / 2, below + metrics.getHeight());
        int yStep = step(yCells, plot.height, 3 * metrics.getHeight());
        for (int k : edges(yCells, yStep)) {
            int py = plot.y + plot.height - edge(plot.height, yCells, k);
            String text = y.label(y.low() + (y.high() - y.low()) * k / yCells);
            int baseline = k == 0 ? plot.y + plot.height : k == yCells ? plot.y + metrics.getAscent()
                    : py + metrics.getAscent() / 2;
            g2.drawString(text, plot.x - 4 - metrics.stringWidth(text), baseline);
            g2.drawLine(plot.x - 3, py, plot.x - 1, py);
        }
        String yName = fit(metrics, y.name(), Math.max(0, plot.height));
        AffineTransform before = g2.getTransform();
        g2.translate(plot.x - LEFT + 4 + metrics.getAscent(), plot.y + (plot.height + metrics.stringWidth(yName)) / 2.0);
        g2.rotate(-Math.PI / 2);
        g2.drawString(yName, 0, 0);
        g2.setTransform(before);
    }

    /** The cell edges labelled: 0, every {@code step}-th (none too near the end), and the end. */
    private static java.util.List<Integer> edges(int cells, int step) {
        java.util.List<Integer> edges = new java.util.ArrayList<>();
        for (int k = 0; k < cells; k += step) {
            if (k == 0 || 2 * (cells - k) >= step) {
                edges.add(k);
            }
        }
        edges.add(cells);
        return edges;
    }

    /** Every how many of {@code cells} cells across {@code length} px a value is written, {@code spacing} px apart at least. */
    private static int step(int cells, int length, int spacing) {
        int most = Math.max(1, length / spacing);
        return Math.max(1, (cells + most - 1) / most);
    }

    /** The colour scale on the right, best at its top, with both ends' fitness and how many cells are filled. */
    private static void scale(Graphics2D g2, FontMetrics metrics, Rectangle plot, FitnessGrid grid) {
        int x = plot.x + plot.width + 12;
        int top = plot.y + metrics.getHeight();
        int bottom = plot.y + plot.height - 2 * metrics.getHeight() - 4;
        g2.setColor(Palette.LABEL);
        g2.drawString("fitness, " + grid.unit(), x, plot.y + metrics.getAscent() - 2);
        if (bottom > top) {
            for (int py = top; py < bottom; py++) {
                g2.setColor(colourOf((bottom - 1 - py) / (double) Math.max(1, bottom - top - 1)));
                g2.drawLine(x, py, x + SCALE_WIDTH - 1, py);
            }
            g2.setColor(Palette.LABEL);
            double best = grid.best();
            double worst = grid.worst();
            g2.drawString(Double.isNaN(best) ? "-" : number(best), x + SCALE_WIDTH + 4, top + metrics.getAscent());
            g2.drawString(Double.isNaN(worst) ? "-" : number(worst), x + SCALE_WIDTH + 4, bottom);
        }
        int swatch = plot.y + plot.height - metrics.getHeight() - 2;
        g2.setColor(Palette.PLOT_BACKGROUND);
        g2.fillRect(x, swatch, SCALE_WIDTH, metrics.getHeight());
        g2.setColor(Palette.GRID);
        g2.drawRect(x, swatch, SCALE_WIDTH - 1, metrics.getHeight() - 1);
        g2.setColor(Palette.LABEL);
        g2.drawString("empty", x + SCALE_WIDTH + 4, swatch + metrics.getAscent());
    }

    /** A fitness as the scale writes it. */
    public static String number(double value) {
        return String.format(Locale.ROOT, Math.abs(value) >= 100 ? "%.0f" : "%.1f", value);
    }

    /** {@code text}, cut with an ellipsis to fit {@code room} px. */
    static String fit(FontMetrics metrics, String text, int room) {
        if (metrics.stringWidth(text) <= room) {
            return text;
        }
        String cut = text;
        while (!cut.isEmpty() && metrics.stringWidth(cut + "…") > room) {
            cut = cut.substring(0, cut.length() - 1);
        }
        return cut + "…";
    }
}
