package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;

/**
 * Bodies side by side at rest, one per cell, each under its label, all at one scale so that
 * their sizes compare: what evolution made of a starting body, which is drawn faintly behind
 * each. Parts are drawn in the world painter's colours, the tracked part outlined brighter,
 * joints as dots. Stateless.
 */
public final class BodySheet {
    static final int CELL_WIDTH = 220;
    /** The tallest a cell gets; a flat body's cells are as tall as its bodies need. */
    static final int MAX_CELL_HEIGHT = 150;
    static final int COLUMNS = 5;
    private static final int MARGIN = 14;
    private static final int LABEL_HEIGHT = 18;
    private static final Color START = new Color(90, 96, 112);

    private BodySheet() {
    }

    /**
     * A sheet of {@code bodies} under {@code labels} (one each), {@code start} faintly behind
     * every one, at most {@link #COLUMNS} to a row.
     */
    public static BufferedImage draw(BodyDefinition start, List<BodyDefinition> bodies, List<String> labels) {
        if (bodies.size() != labels.size() || bodies.isEmpty()) {
            throw new IllegalArgumentException("one label per body, and at least one body");
        }
        int columns = Math.min(COLUMNS, bodies.size());
        int rows = (bodies.size() + columns - 1) / columns;
        double[] box = bounds(start, bodies);
        double scale = Math.min((CELL_WIDTH - 2.0 * MARGIN) / (box[2] - box[0]),
                (MAX_CELL_HEIGHT - 2.0 * MARGIN - LABEL_HEIGHT) / (box[3] - box[1]));
        int cellHeight = (int) Math.ceil(2 * MARGIN + LABEL_HEIGHT + (box[3] - box[1]) * scale);
        BufferedImage image = new BufferedImage(columns * CELL_WIDTH, rows * cellHeight, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setColor(Palette.BACKGROUND);
            g.fillRect(0, 0, image.getWidth(), image.getHeight());
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
            for (int k = 0; k < bodies.size(); k++) {
                int left = (k % columns) * CELL_WIDTH;
                int top = (k / columns) * cellHeight;
                AffineTransform cell = new AffineTransform();
                cell.translate(left + MARGIN, top + MARGIN + LABEL_HEIGHT);
                cell.scale(scale, scale);
                cell.translate(-box[0], -box[1]);
                paint(g, cell, start, true);
                paint(g, cell, bodies.get(k), false);
                g.setColor(Palette.LABEL);
                g.drawString(labels.get(k), left + MARGIN, top + MARGIN + 4);
            }
        } finally {
            g.dispose();
        }
        return image;
    }

    /**
     * Draws {@code body} at rest, as its definition places its parts, fitted and centred in
     * the box {@code x}, {@code y}, {@code width} x {@code height} of {@code g}: a preview or a
     * thumbnail. {@code g}'s colour, stroke and hints are left as they were.
     */
    public static void drawFitted(Graphics2D g, BodyDefinition body, double x, double y, double width,
                                  double height) {
        double[] box = bounds(body, List.of());
        double w = Math.max(1, box[2] - box[0]);
        double h = Math.max(1, box[3] - box[1]);
        double scale = Math.min(width / w, height / h);
        AffineTransform cell = new AffineTransform();
        cell.translate(x + (width - w * scale) / 2, y + (height - h * scale) / 2);
        cell.scale(scale, scale);
        cell.translate(-box[0], -box[1]);
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            paint(g2, cell, body, false);
        } finally {
            g2.dispose();
        }
    }

    /** The box around every body, px: left, top, right, bottom. */
    private static double[] bounds(BodyDefinition start, List<BodyDefinition> bodies) {
        double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};
        for (BodyDefinition body : concat(start, bodies)) {
            for (BodyDefinition.Part part : body.parts()) {
                box[0] = Math.min(box[0], part.xPx() - part.halfExtentX());
                box[1] = Math.min(box[1], part.yPx() - part.halfExtentY());
                box[2] = Math.max(box[2], part.xPx() + part.halfExtentX());
                box[3] = Math.max(box[3], part.yPx() + part.halfExtentY());
            }
        }
        return box;
    }

    private static List<BodyDefinition> concat(BodyDefinition start, List<BodyDefinition> bodies) {
        List<BodyDefinition> all = new java.util.ArrayList<>(bodies);
        all.add(start);
        return all;
    }

    private static void paint(Graphics2D g, AffineTransform cell, BodyDefinition body, boolean faint) {
        for (int i = 0; i < body.partCount(); i++) {
            BodyDefinition.Part part = body.part(i);
            AffineTransform at = new AffineTransform(cell);
            at.translate(part.xPx(), part.yPx());
            at.rotate(part.angle());
            var shape = at.createTransformedShape(new Rectangle2D.Double(-part.widthPx() / 2, -part.heightPx() / 2,
                    part.widthPx(), part.heightPx()));
            if (faint) {
                g.setColor(START);
                g.setStroke(new BasicStroke(1f));
                g.draw(shape);
                continue;
            }
            g.setColor(WorldPainter.WORM_FILL);
            g.fill(shape);
            g.setColor(i == body.tracked() ? WorldPainter.HIGHLIGHT : WorldPainter.WORM_OUTLINE);
            g.setStroke(new BasicStroke(i == body.tracked() ? 2f : 1.2f));
            g.draw(shape);
        }
        if (faint) {
            return;
        }
        g.setColor(WorldPainter.JOINT);
        for (BodyDefinition.Joint joint : body.joints()) {
            double[] p = {joint.xPx(), joint.yPx()};
            cell.transform(p, 0, p, 0, 1);
            g.fill(new Ellipse2D.Double(p[0] - 2, p[1] - 2, 4, 4));
        }
    }
}
