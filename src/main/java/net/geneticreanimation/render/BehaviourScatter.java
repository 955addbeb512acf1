package net.geneticreanimation.render;

import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Objects;

/**
 * The behaviours of a novelty search as a scatter over two descriptors: the archive's in one
 * colour, the newest generation's in another, drawn over them, and one marked point outlined.
 * Points beyond an axis's range are drawn at its edge. The same geometry paints and picks
 * ({@link #pointAt}). Needs no display. Stateless and thread-safe.
 */
public final class BehaviourScatter {
    /** A point's size, px. */
    public static final int DOT = 5;
    /** How far from a point, px, a click still picks it. */
    public static final int REACH = 6;
    public static final Color ARCHIVE = Palette.BAND;
    public static final Color NEWEST = Palette.MAX;

    /** A behaviour at ({@code x}, {@code y}), of the newest generation or of the archive. Immutable. */
    public record Point(double x, double y, boolean newest) {
        public Point {
            if (!Double.isFinite(x) || !Double.isFinite(y)) {
                throw new IllegalArgumentException("a behaviour is finite, was (" + x + ", " + y + ")");
            }
        }
    }

    private BehaviourScatter() {
    }

    /** Where the points are drawn in a picture {@code width} x {@code height}: the map's plot area. */
    public static Rectangle plotArea(int width, int height) {
        Rectangle area = MapPainter.plotArea(width, height);
        // No colour scale on the right: a legend of two names.
        return new Rectangle(area.x, area.y, Math.max(0, width - area.x - 16), area.height);
    }

    /** The pixel at the centre of {@code point}'s dot. */
    public static java.awt.Point position(DescriptorAxis x, DescriptorAxis y, int width, int height, Point point) {
        Rectangle plot = plotArea(width, height);
        double fx = Math.max(0, Math.min(1, x.fraction(point.x())));
        double fy = Math.max(0, Math.min(1, y.fraction(point.y())));
        return new java.awt.Point(plot.x + (int) Math.round(fx * (plot.width - 1)),
                plot.y + plot.height - 1 - (int) Math.round(fy * (plot.height - 1)));
    }

    /** The position in {@code points} of the one drawn nearest ({@code px}, {@code py}) within {@link #REACH}, or -1; the newest win ties, being drawn on top. */
    public static int pointAt(DescriptorAxis x, DescriptorAxis y, int width, int height, List<Point> points,
                              int px, int py) {
        int found = -1;
        long nearest = (long) REACH * REACH + 1;
        for (int k = 0; k < points.size(); k++) {
            java.awt.Point at = position(x, y, width, height, points.get(k));
            long d = (long) (at.x - px) * (at.x - px) + (long) (at.y - py) * (at.y - py);
            boolean over = found >= 0 && points.get(k).newest() && !points.get(found).newest();
            if (d < nearest || d == nearest && over) {
                nearest = d;
                found = k;
            }
        }
        return found;
    }

    /** {@code points} as a picture {@code width} x {@code height}, with {@code caption} above (null: none). */
    public static BufferedImage image(DescriptorAxis x, DescriptorAxis y, List<Point> points, int width, int height,
                                      String caption) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            paint(g, width, height, x, y, points, caption, -1);
        } finally {
            g.dispose();
        }
        return image;
    }

    /** Paints {@code points} (the archive's first, then the newest over them), {@code marked} (a position, or -1) outlined. */
    public static void paint(Graphics2D g, int width, int height, DescriptorAxis x, DescriptorAxis y,
                             List<Point> points, String caption, int marked) {
        Objects.requireNonNull(points, "points");
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            Rectangle plot = plotArea(width, height);
            FontMetrics metrics = MapPainter.frame(g2, width, height, plot);
            int archived = 0;
            for (boolean newest : new boolean[] {false, true}) {
                g2.setColor(newest ? NEWEST : ARCHIVE);
                for (Point point : points) {
                    if (point.newest() == newest) {
                        java.awt.Point at = position(x, y, width, height, point);
                        g2.fillRect(at.x - DOT / 2, at.y - DOT / 2, DOT, DOT);
                        archived += newest ? 0 : 1;
                    }
                }
            }
            if (marked >= 0 && marked < points.size()) {
                java.awt.Point at = position(x, y, width, height, points.get(marked));
                g2.setColor(MapPainter.MARK);
                g2.drawRect(at.x - DOT / 2 - 2, at.y - DOT / 2 - 2, DOT + 3, DOT + 3);
            }
            g2.setColor(Palette.GRID);
            g2.drawRect(plot.x - 1, plot.y - 1, plot.width + 1, plot.height + 1);
            MapPainter.axes(g2, metrics, plot, x, 4, y, 4);
            int legendY = plot.y + metrics.getAscent() + 2;
            String archive = "archive " + archived;
            String newest = "newest " + (points.size() - archived);
            int legendX = plot.x + plot.width - metrics.stringWidth(archive) - metrics.stringWidth(newest) - 2 * DOT - 16;
            g2.setColor(ARCHIVE);
            g2.fillRect(legendX, legendY - DOT - 1, DOT, DOT);
            g2.setColor(Palette.LABEL);
            g2.drawString(archive, legendX + DOT + 3, legendY);
            legendX += DOT + 3 + metrics.stringWidth(archive) + 8;
            g2.setColor(NEWEST);
            g2.fillRect(legendX, legendY - DOT - 1, DOT, DOT);
            g2.setColor(Palette.LABEL);
            g2.drawString(newest, legendX + DOT + 3, legendY);
            if (caption != null) {
                g2.drawString(MapPainter.fit(metrics, caption, width - 8), 4, metrics.getAscent() + 3);
            }
        } finally {
            g2.dispose();
        }
    }
}
