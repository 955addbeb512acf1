package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.util.Optional;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.sim.BrainReading;

/**
 * A brain of {@link BrainPainter#MATRIX_FROM_NODES} nodes or more drawn as the matrix of its
 * weights, where a ring of lines would be a tangle: a row per node, numbered at the left, then
 * its input and its value; a column per node, numbered at the top; the weight from node j to
 * node i in row i, column j. Numbers are written every row (column) where they have room, else
 * every second, fifth or tenth. Immutable.
 *
 * @param x0   the left edge of the row numbers
 * @param top  the top edge of row 0 (below the header and the column numbers)
 * @param cell a cell's side, px
 */
record BrainMatrix(double x0, double top, double cell) {
    /** Room for a row's number at the left, and for the column numbers above the rows. */
    static final double NUMBER_WIDTH = 14;
    static final double NUMBER_HEIGHT = 11;

    static BrainMatrix of(int nodes, int width, int height) {
        double top = 18 + NUMBER_HEIGHT;
        double cell = Math.max(1, Math.floor(Math.min((width - 8 - NUMBER_WIDTH) / (nodes + 2.5),
                (height - BrainPainter.LEGEND_HEIGHT_PX - top - 2) / nodes)));
        return new BrainMatrix(4, top, cell);
    }

    double inputX() {
        return x0 + NUMBER_WIDTH;
    }

    double nodeX() {
        return inputX() + cell;
    }

    double weightX(int from) {
        return inputX() + (2.5 + from) * cell;
    }

    double rowY(int i) {
        return top + i * cell;
    }

    /** The row at height {@code y}, or -1. */
    int rowAt(double y, int nodes) {
        int row = (int) Math.floor((y - top) / cell);
        return y >= top && row < nodes ? row : -1;
    }

    /** The weight's cell under ({@code x}, {@code y}): {to, from}, or empty off the weights. */
    Optional<int[]> weightAt(double x, double y, int nodes) {
        int to = rowAt(y, nodes);
        int from = (int) Math.floor((x - weightX(0)) / cell);
        return to >= 0 && x >= weightX(0) && from < nodes ? Optional.of(new int[] {to, from}) : Optional.empty();
    }

    /** Every weight's cell, coloured by its sign and strength relative to the {@code strongest}, and the numbers. */
    void paintWeights(Graphics2D g, Genome genome, double strongest) {
        int nodes = net.geneticreanimation.brain.Brain.sideOf(genome.length());
        for (int to = 0; to < nodes; to++) {
            for (int from = 0; from < nodes; from++) {
                double strength = genome.gene(to * nodes + from) / strongest;
                g.setColor(strength >= 0 ? Palette.mix(BrainPainter.NEUTRAL, BrainPainter.POSITIVE, Math.min(1, strength))
                        : Palette.mix(BrainPainter.NEUTRAL, BrainPainter.NEGATIVE, Math.min(1, -strength)));
                g.fill(new Rectangle2D.Double(weightX(from), rowY(to), cell, cell));
            }
        }
        paintNumbers(g, nodes);
    }

    private void paintNumbers(Graphics2D g, int nodes) {
        FontMetrics metrics = g.getFontMetrics();
        double widest = metrics.stringWidth(Integer.toString(nodes - 1)) + 2;
        int every = everyNth(Math.max(widest, metrics.getAscent()) / cell);
        g.setColor(BrainPainter.LABEL);
        for (int k = 0; k < nodes; k += every) {
            String number = Integer.toString(k);
            float textWidth = metrics.stringWidth(number);
            g.drawString(number, (float) (weightX(k) + (cell - textWidth) / 2), (float) (top - 2));
            g.drawString(number, (float) (inputX() - textWidth - 2),
                    (float) (rowY(k) + (cell + metrics.getAscent()) / 2 - 1));
        }
    }

    /** The smallest of 1, 2, 5, 10, 20 ... at least {@code cellsPerNumber}. */
    private static int everyNth(double cellsPerNumber) {
        int[] steps = {1, 2, 5};
        for (int scale = 1; ; scale *= 10) {
            for (int step : steps) {
                if (step * scale >= cellsPerNumber) {
                    return step * scale;
                }
            }
        }
    }

    /** Each node's input and value at the left of its row, outlined where it drives a joint. */
    void paintState(Graphics2D g, int nodes, BrainReading reading, NodeRoles roles, boolean read, boolean known) {
        for (int i = 0; i < nodes; i++) {
            boolean hasInput = known ? roles.hasInput(i) : i < nodes - 1;
            if (hasInput) {
                g.setColor(BrainPainter.colourOf(read ? reading.input(i) : 0));
                g.fill(new Rectangle2D.Double(inputX(), rowY(i), cell, cell));
            }
            g.setColor(BrainPainter.colourOf(read ? reading.node(i) : 0));
            Rectangle2D.Double node = new Rectangle2D.Double(nodeX(), rowY(i), cell, cell);
            g.fill(node);
            if (known && roles.drivesJoint(i)) {
                g.setColor(BrainPainter.NEEDLE);
                g.setStroke(new BasicStroke(1f));
                g.draw(new Rectangle2D.Double(node.x + 0.5, node.y + 0.5, node.width - 1, node.height - 1));
            }
        }
    }
}
