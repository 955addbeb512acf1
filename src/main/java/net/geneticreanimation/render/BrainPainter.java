package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Point2D;
import java.awt.geom.QuadCurve2D;
import java.awt.geom.Rectangle2D;
import java.util.Locale;
import net.geneticreanimation.brain.Brain;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.sim.BrainReading;

/**
 * Draws the brain at work: its nodes on a circle, each filled with its value's colour (blue
 * for -1, dark for 0, amber for +1); every weight as an arc from node j to node i (a loop for a
 * node's arc to itself), amber for positive and blue for negative, the stronger the thicker
 * and more opaque, with a dot where it arrives; each input, as the node receives it, in a small
 * square outside its node; and each joint's target angle (node value times π) as a needle
 * from its node, or for a muscle the rest length it asks for as a bar across its node (full
 * width relaxed, none fully contracted). A legend at the bottom says what colour, line width, square and needle mean.
 * Each node is labelled with its number and value where the label has room: labels never
 * overlap, and where one would, it moves outside the ring or is left out (a view names each
 * node's role on hover, {@link NodeRoles}). Any number of nodes: the count comes from the genome.
 *
 * <p>Needs no display. Stateless and thread-safe.
 */
public final class BrainPainter {
    public static final Color BACKGROUND = Palette.BACKGROUND;
    public static final Color NEGATIVE = new Color(90, 160, 240);
    public static final Color POSITIVE = new Color(235, 170, 60);
    public static final Color NEUTRAL = new Color(45, 48, 58);
    static final Color LABEL = Palette.LABEL;
    static final Color NEEDLE = new Color(235, 237, 245);

    /** The legend's lines, at the bottom of the view. */
    static final String[] LEGEND = {"colour: value -1", "line: weight j->i, dot at i; wider: stronger",
            "square: input; needle: target angle; bar: muscle"};
    /** The legend of a brain drawn as a matrix. */
    static final String[] MATRIX_LEGEND = {"colour: value -1", "row i, column j: weight j->i",
            "left: input, node; outlined: drives"};
    /**
     * From this many nodes the brain is drawn as a matrix of its weights, a row per node with
     * its input and value at the left: a ring of that many nodes, every pair joined twice, is a
     * tangle no one can read.
     */
    public static final int MATRIX_FROM_NODES = 9;
    private static final int LINE_PX = 12;
    /** The height the legend takes at the bottom of the view, with room for its last line's descenders at any scale. */
    public static final int LEGEND_HEIGHT_PX = LEGEND.length * LINE_PX + 8;

    /** Where node {@code i} of {@code nodes} sits in a {@code width} x {@code height} view. */
    public static Point2D.Double nodeCentre(int i, int nodes, int width, int height) {
        if (nodes >= MATRIX_FROM_NODES) {
            BrainMatrix m = BrainMatrix.of(nodes, width, height);
            return new Point2D.Double(m.nodeX() + m.cell() / 2, m.rowY(i) + m.cell() / 2);
        }
        double cx = width / 2.0;
        double cy = ringCentreY(height);
        double radius = ringRadius(width, height);
        // Node 0 at the top, then clockwise.
        double angle = -Math.PI / 2 + 2 * Math.PI * i / nodes;
        return new Point2D.Double(cx + radius * Math.cos(angle), cy + radius * Math.sin(angle));
    }

    private static double ringCentreY(int height) {
        return (height - LEGEND_HEIGHT_PX) / 2.0 + 6;
    }

    private static double ringRadius(int width, int height) {
        // Room outside the ring for each node's input square and label.
        return Math.max(10, Math.min(width, height - LEGEND_HEIGHT_PX - 16) / 2.0 - 46);
    }

    /** The weight under the point ({@code x}, {@code y}) of a brain drawn as a matrix: {to, from}; else empty. */
    public static java.util.Optional<int[]> weightAt(double x, double y, int nodes, int width, int height) {
        return nodes >= MATRIX_FROM_NODES ? BrainMatrix.of(nodes, width, height).weightAt(x, y, nodes)
                : java.util.Optional.empty();
    }

    /** The node under the point ({@code x}, {@code y}) of the view, or -1. */
    public static int nodeAt(double x, double y, int nodes, int width, int height) {
        if (nodes >= MATRIX_FROM_NODES) {
            BrainMatrix m = BrainMatrix.of(nodes, width, height);
            int row = m.rowAt(y, nodes);
            return row >= 0 && x >= m.inputX() && x < m.weightX(0) ? row : -1;
        }
        double radius = nodeRadius(width, height, nodes);
        for (int i = 0; i < nodes; i++) {
            if (nodeCentre(i, nodes, width, height).distance(x, y) <= radius + 2) {
                return i;
            }
        }
        return -1;
    }

    /**
     * Where each node's label goes (its text's box; null where it is left out), for labels as
     * wide as {@code labelWidth} and {@code labelHeight} tall: beside the node inside the ring,
     * else outside it beyond the input square, else left out; no two boxes overlap, and each
     * lies within the view above the legend.
     */
    public static Rectangle2D.Double[] labelBoxes(int nodes, int width, int height, double labelWidth,
                                                  double labelHeight) {
        Rectangle2D.Double[] boxes = new Rectangle2D.Double[nodes];
        if (nodes >= MATRIX_FROM_NODES) {
            // A matrix names its nodes on hover only.
            return boxes;
        }
        double radius = nodeRadius(width, height, nodes);
        double centreY = ringCentreY(height);
        Rectangle2D.Double room = new Rectangle2D.Double(1, 16, width - 2, height - LEGEND_HEIGHT_PX - 17);
        for (int i = 0; i < nodes; i++) {
            Point2D.Double c = nodeCentre(i, nodes, width, height);
            double dx = c.x - width / 2.0;
            double dy = c.y - centreY;
            double length = Math.max(1e-9, Math.hypot(dx, dy));
            double ux = dx / length;
            double uy = dy / length;
            double inputReach = radius + Math.max(6, radius * 0.9) * 2 + 2;
            double[] reaches = {-(radius + 4), inputReach};
            for (double reach : reaches) {
                // The box's centre lies along the radius, pushed by half its size the way it points.
                double bx = c.x + ux * (Math.abs(reach) + labelWidth / 2) * Math.signum(reach);
                double by = c.y + uy * (Math.abs(reach) + labelHeight / 2) * Math.signum(reach);
                Rectangle2D.Double box = new Rectangle2D.Double(bx - labelWidth / 2, by - labelHeight / 2, labelWidth,
                        labelHeight);
                if (room.contains(box) && !overlapsAny(box, boxes)) {
                    boxes[i] = box;
                    break;
                }
            }
        }
        return boxes;
    }

    private static boolean overlapsAny(Rectangle2D.Double box, Rectangle2D.Double[] placed) {
        for (Rectangle2D.Double other : placed) {
            if (other != null && other.intersects(box)) {
                return true;
            }
        }
        return false;
    }

    /** The colour of a value in [-1, 1]. */
    public static Color colourOf(double value) {
        double v = Math.max(-1, Math.min(1, Double.isFinite(value) ? value : 0));
        return v >= 0 ? Palette.mix(NEUTRAL, POSITIVE, v) : Palette.mix(NEUTRAL, NEGATIVE, -v);
    }

    /**
     * Paints the brain of {@code genome} as {@code reading} shows it (NONE: at rest) over the
     * whole {@code width} x {@code height} area at the origin of {@code g}.
     *
     * @param outputs how many nodes set a joint's target angle (the first ones)
     */
    public void paint(Graphics2D g, int width, int height, Genome genome, BrainReading reading, int outputs) {
        paintWeights(g, width, height, genome);
        paintState(g, width, height, genome, reading, outputs);
    }

    /**
     * The part that never changes during a replay: the background, the title and the weights'
     * arcs. A view may draw it once into an image and then only {@link #paintState} per frame.
     */
    public void paintWeights(Graphics2D g, int width, int height, Genome genome) {
        paintWeights(g, width, height, genome, HEADER);
    }

    /** The header of the window's brain view, which names each node's role on hover. */
    public static final String HEADER = "brain (point at a node for its role)";

    /** As {@link #paintWeights(Graphics2D, int, int, Genome)}, headed {@code header} (a GIF's cannot be pointed at). */
    public void paintWeights(Graphics2D g, int width, int height, Genome genome, String header) {
        Graphics2D g2 = prepare(g);
        try {
            g2.setColor(BACKGROUND);
            g2.fillRect(0, 0, width, height);
            g2.setColor(LABEL);
            g2.drawString(header, 6, 13);
            int nodes = genome == null ? 0 : Brain.sideOf(genome.length());
            paintLegend(g2, width, height, nodes >= MATRIX_FROM_NODES ? MATRIX_LEGEND : LEGEND);
            if (genome == null) {
                return;
            }
            double strongest = 1e-9;
            for (int k = 0; k < genome.length(); k++) {
                strongest = Math.max(strongest, Math.abs(genome.gene(k)));
            }
            if (nodes >= MATRIX_FROM_NODES) {
                BrainMatrix.of(nodes, width, height).paintWeights(g2, genome, strongest);
                return;
            }
            double nodeRadius = nodeRadius(width, height, nodes);
            for (int to = 0; to < nodes; to++) {
                for (int from = 0; from < nodes; from++) {
                    paintArc(g2, width, height, nodes, from, to, genome.gene(to * nodes + from) / strongest, nodeRadius);
                }
            }
        } finally {
            g2.dispose();
        }
    }

    /** What the colours, lines, squares and needles mean, in the bottom {@link #LEGEND_HEIGHT_PX}. */
    private static void paintLegend(Graphics2D g, int width, int height, String[] legend) {
        FontMetrics metrics = g.getFontMetrics();
        float y = height - LEGEND_HEIGHT_PX + 2 + metrics.getAscent();
        g.setColor(LABEL);
        g.drawString(legend[0], 6, y);
        // The value scale: -1, 0 and +1 as swatches after the words.
        float x = 6 + metrics.stringWidth(legend[0]) + 4;
        String[] marks = {"", " 0", " +1"};
        double[] values = {-1, 0, 1};
        for (int k = 0; k < values.length; k++) {
            g.setColor(LABEL);
            g.drawString(marks[k], x, y);
            x += metrics.stringWidth(marks[k]) + 2;
            g.setColor(colourOf(values[k]));
            g.fill(new Rectangle2D.Double(x, y - metrics.getAscent() + 2, 9, 9));
            g.setColor(LABEL);
            g.draw(new Rectangle2D.Double(x, y - metrics.getAscent() + 2, 9, 9));
            x += 12;
        }
        for (int line = 1; line < legend.length; line++) {
            g.drawString(legend[line], 6, y + line * LINE_PX);
        }
    }

    /** The part that changes step by step: nodes, inputs and the joints' target angles, over {@link #paintWeights}. */
    public void paintState(Graphics2D g, int width, int height, Genome genome, BrainReading reading, int outputs) {
        paintState(g, width, height, genome, reading, genome == null ? null : originalRoles(genome, outputs));
    }

    /** The roles the original's layout gives: inputs to all nodes but the last, the first {@code outputs} drive joints. */
    private static NodeRoles originalRoles(Genome genome, int outputs) {
        int nodes = Brain.sideOf(genome.length());
        java.util.List<String> inputs = new java.util.ArrayList<>();
        for (int i = 0; i < nodes; i++) {
            inputs.add(i < nodes - 1 ? "input " + (i + 1) : null);
        }
        return new NodeRoles(inputs, outputs);
    }

    /** As {@link #paintState(Graphics2D, int, int, Genome, BrainReading, int)}, each node drawn as {@code roles} say. */
    public void paintState(Graphics2D g, int width, int height, Genome genome, BrainReading reading, NodeRoles roles) {
        if (genome == null) {
            return;
        }
        Graphics2D g2 = prepare(g);
        try {
            int nodes = Brain.sideOf(genome.length());
            double nodeRadius = nodeRadius(width, height, nodes);
            boolean read = reading.size() == nodes;
            boolean known = roles != null && roles.nodes() == nodes;
            if (nodes >= MATRIX_FROM_NODES) {
                BrainMatrix.of(nodes, width, height).paintState(g2, nodes, reading, roles, read, known);
                return;
            }
            FontMetrics metrics = g2.getFontMetrics();
            Rectangle2D.Double[] labels = labelBoxes(nodes, width, height, labelWidth(metrics, nodes),
                    metrics.getAscent() + metrics.getDescent());
            for (int i = 0; i < nodes; i++) {
                double value = read ? reading.node(i) : 0;
                paintNode(g2, width, height, nodes, i, value, read ? reading.input(i) : 0,
                        known ? roles.hasInput(i) : i < nodes - 1, known && roles.drivesJoint(i),
                        known && roles.drivesMuscle(i), nodeRadius);
                if (labels[i] != null) {
                    g2.setColor(LABEL);
                    g2.drawString(label(i, value), (float) labels[i].x, (float) (labels[i].y + metrics.getAscent()));
                }
            }
        } finally {
            g2.dispose();
        }
    }

    private static String label(int i, double value) {
        return String.format(Locale.ROOT, "%d: %+.2f", i, value);
    }

    /** The widest label of {@code nodes} nodes: the widest number with the widest value. */
    static double labelWidth(FontMetrics metrics, int nodes) {
        return Math.max(metrics.stringWidth(label(nodes - 1, -1)), metrics.stringWidth(label(nodes - 1, 1)));
    }

    private static final Font FONT = new Font(Font.SANS_SERIF, Font.PLAIN, 10);

    private static Graphics2D prepare(Graphics2D g) {
        Graphics2D g2 = (Graphics2D) g.create();
        g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g2.setFont(FONT);
        return g2;
    }

    private static double nodeRadius(int width, int height, int nodes) {
        return Math.max(5, Math.min(16, ringRadius(width, height) * Math.sin(Math.PI / nodes) * 0.45));
    }

    private static void paintArc(Graphics2D g, int width, int height, int nodes, int from, int to, double strength,
                                 double nodeRadius) {
        Color base = strength >= 0 ? POSITIVE : NEGATIVE;
        double magnitude = Math.min(1, Math.abs(strength));
        g.setColor(new Color(base.getRed(), base.getGreen(), base.getBlue(), (int) Math.round(40 + 200 * magnitude)));
        g.setStroke(new BasicStroke((float) (0.5 + 3.0 * magnitude), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        Point2D.Double a = nodeCentre(from, nodes, width, height);
        Point2D.Double b = nodeCentre(to, nodes, width, height);
        Point2D.Double centre = new Point2D.Double(width / 2.0, ringCentreY(height));
        if (from == to) {
            // A loop just outside the ring.
            double dx = a.x - centre.x;
            double dy = a.y - centre.y;
            double length = Math.max(1e-9, Math.hypot(dx, dy));
            double loop = nodeRadius * 0.9;
            double lx = a.x + dx / length * (nodeRadius + loop * 0.6);
            double ly = a.y + dy / length * (nodeRadius + loop * 0.6);
            g.draw(new Ellipse2D.Double(lx - loop, ly - loop, 2 * loop, 2 * loop));
            return;
        }
        // Bent to the right of its direction, so the arcs j->i and i->j never lie on each other.
        double mx = (a.x + b.x) / 2;
        double my = (a.y + b.y) / 2;
        double nx = -(b.y - a.y);
        double ny = b.x - a.x;
        double bend = 0.18;
        QuadCurve2D.Double curve = new QuadCurve2D.Double(a.x, a.y, mx + nx * bend, my + ny * bend, b.x, b.y);
        g.draw(curve);
        // Where it arrives: a dot on the curve just outside the target node.
        double t = 1 - Math.min(0.45, (nodeRadius + 4) / Math.max(1, a.distance(b)));
        double px = (1 - t) * (1 - t) * a.x + 2 * (1 - t) * t * (mx + nx * bend) + t * t * b.x;
        double py = (1 - t) * (1 - t) * a.y + 2 * (1 - t) * t * (my + ny * bend) + t * t * b.y;
        double dot = 1.5 + 2 * magnitude;
        g.fill(new Ellipse2D.Double(px - dot, py - dot, 2 * dot, 2 * dot));
    }

    private static void paintNode(Graphics2D g, int width, int height, int nodes, int i, double value, double input,
                                  boolean hasInput, boolean drivesJoint, boolean drivesMuscle, double radius) {
        Point2D.Double c = nodeCentre(i, nodes, width, height);
        Point2D.Double centre = new Point2D.Double(width / 2.0, ringCentreY(height));
        double dx = c.x - centre.x;
        double dy = c.y - centre.y;
        double length = Math.max(1e-9, Math.hypot(dx, dy));
        double ux = dx / length;
        double uy = dy / length;
        if (hasInput) {
            double side = Math.max(6, radius * 0.9);
            double sx = c.x + ux * (radius + side * 1.4);
            double sy = c.y + uy * (radius + side * 1.4);
            g.setColor(LABEL);
            g.setStroke(new BasicStroke(1f));
            g.draw(new Line2D.Double(sx - ux * side / 2, sy - uy * side / 2, c.x + ux * radius, c.y + uy * radius));
            Rectangle2D.Double box = new Rectangle2D.Double(sx - side / 2, sy - side / 2, side, side);
            g.setColor(colourOf(input));
            g.fill(box);
            g.setColor(LABEL);
            g.draw(box);
        }
        Ellipse2D.Double disc = new Ellipse2D.Double(c.x - radius, c.y - radius, 2 * radius, 2 * radius);
        g.setColor(colourOf(value));
        g.fill(disc);
        g.setColor(LABEL);
        g.setStroke(new BasicStroke(1.2f));
        g.draw(disc);
        if (drivesMuscle) {
            // The muscle's asked-for rest length as a bar across the node: full width relaxed
            // (value -1, the longest), none fully contracted (+1).
            double half = radius * 0.95 * (1 - value) / 2;
            g.setColor(NEEDLE);
            g.setStroke(new BasicStroke(2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND));
            g.draw(new Line2D.Double(c.x - half, c.y, c.x + half, c.y));
        } else if (drivesJoint) {
            // The joint's target angle, node value times pi, as a needle (0: pointing right).
            double angle = value * Math.PI;
            g.setColor(NEEDLE);
            g.setStroke(new BasicStroke(1.6f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(new Line2D.Double(c.x, c.y, c.x + Math.cos(angle) * radius * 0.95, c.y + Math.sin(angle) * radius * 0.95));
        }
    }
}
