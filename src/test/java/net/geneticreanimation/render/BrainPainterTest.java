package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Graphics2D;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.util.HashSet;
import java.util.Set;
import net.geneticreanimation.brain.Brain;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.sim.BrainReading;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.sim.ReplayTrackTest;
import org.junit.jupiter.api.Test;

/** The brain drawn from a replay: node colours follow the node values step by step. */
class BrainPainterTest {
    private static final int SIZE = 240;

    private static BufferedImage paint(Genome genome, ReplayFrame frame) {
        BufferedImage image = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new BrainPainter().paint(g, SIZE, SIZE, genome, frame.brain(), frame.pose().parts() - 1);
        g.dispose();
        return image;
    }

    /**
     * The colour of each node's disc, a little off its centre on the side away from its joint's
     * needle (which starts at the centre and points at the target angle, value times pi).
     */
    private static int[] nodeColours(BufferedImage image, double[] values) {
        int nodes = values.length;
        int[] colours = new int[nodes];
        for (int i = 0; i < nodes; i++) {
            Point2D.Double c = BrainPainter.nodeCentre(i, nodes, SIZE, SIZE);
            double away = values[i] * Math.PI + Math.PI;
            colours[i] = image.getRGB((int) Math.round(c.x + 3 * Math.cos(away)),
                    (int) Math.round(c.y + 3 * Math.sin(away))) & 0xFFFFFF;
        }
        return colours;
    }

    @Test
    void theNodesColoursChangeAsTheReplaySteps() throws InterruptedException {
        Genome genome = ReplayTrackTest.genome(11);
        ReplayTrack track = new ReplayTrack("brain", genome, ReplayTrackTest.PHYSICS, Blueprint.ORIGINAL, 400, Double.NaN);
        track.simulate();
        int nodes = Brain.sideOf(genome.length());

        Set<String> seen = new HashSet<>();
        int[] atRest = nodeColours(paint(genome, track.frame(0)), track.frame(0).brain().nodes());
        for (int colour : atRest) {
            assertThat(colour).as("a node at rest is neutral").isEqualTo(BrainPainter.colourOf(0).getRGB() & 0xFFFFFF);
        }
        for (int step : new int[] {1, 50, 100, 200, 400}) {
            ReplayFrame frame = track.frame(step);
            int[] colours = nodeColours(paint(genome, frame), frame.brain().nodes());
            for (int i = 0; i < nodes; i++) {
                assertThat(colours[i]).as("node %d at step %d shows its value", i, step)
                        .isEqualTo(BrainPainter.colourOf(frame.brain().node(i)).getRGB() & 0xFFFFFF);
            }
            seen.add(java.util.Arrays.toString(colours));
        }
        assertThat(seen).as("distinct pictures of the nodes over the replay").hasSizeGreaterThan(2);
    }

    @Test
    void anyNumberOfNodesIsDrawn() {
        for (int nodes : new int[] {3, 5, 8}) {
            double[] genes = new double[nodes * nodes];
            java.util.Arrays.fill(genes, 0.5);
            double[] values = new double[nodes];
            java.util.Arrays.fill(values, 1.0);
            BufferedImage image = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
            Graphics2D g = image.createGraphics();
            new BrainPainter().paint(g, SIZE, SIZE, new Genome(genes), new BrainReading(values, new double[nodes]), 0);
            g.dispose();
            for (int colour : nodeColours(image, values)) {
                assertThat(colour).isEqualTo(BrainPainter.POSITIVE.getRGB() & 0xFFFFFF);
            }
        }
    }

    @Test
    void nodeLabelsNeverOverlapForAnyBrainSizeAndTheOriginalsAreAllShown() {
        java.awt.FontMetrics metrics = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB).createGraphics()
                .getFontMetrics(new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 10));
        for (int size : new int[] {160, 240, 400}) {
            for (int nodes = 1; nodes <= 90; nodes++) {
                java.awt.geom.Rectangle2D.Double[] boxes = BrainPainter.labelBoxes(nodes, size, size,
                        BrainPainter.labelWidth(metrics, nodes), metrics.getHeight());
                for (int i = 0; i < nodes; i++) {
                    for (int j = i + 1; j < nodes; j++) {
                        if (boxes[i] != null && boxes[j] != null) {
                            assertThat(boxes[i].intersects(boxes[j])).as("labels %d and %d of %d nodes at %d px",
                                    i, j, nodes, size).isFalse();
                        }
                    }
                }
            }
        }
        java.awt.geom.Rectangle2D.Double[] original = BrainPainter.labelBoxes(5, SIZE, SIZE,
                BrainPainter.labelWidth(metrics, 5), metrics.getHeight());
        assertThat(original).as("every node of the original brain is labelled").doesNotContainNull();
    }

    @Test
    void eachNodeIsNamedByItsRole() {
        NodeRoles roles = NodeRoles.of(Blueprint.ORIGINAL);
        assertThat(roles.nodes()).isEqualTo(5);
        assertThat(roles.describe(0)).isEqualTo("node 0: input height at joint 1, drives joint 1");
        assertThat(roles.describe(3)).isEqualTo("node 3: input height at joint 4, drives joint 4");
        assertThat(roles.describe(4)).isEqualTo("node 4: free (only feeds back)");
    }

    @Test
    void aMuscleWormsNodesAreNamedByTheMuscleTheyDrive() {
        NodeRoles roles = NodeRoles.of(Blueprint.ORIGINAL.forJoint(net.geneticreanimation.creature.JointKind.MUSCLE));
        assertThat(roles.nodes()).isEqualTo(9);
        assertThat(roles.describe(0)).isEqualTo("node 0: input height at joint 1, drives the top muscle of joint 1");
        assertThat(roles.describe(3)).isEqualTo("node 3: input height at joint 4, drives the bottom muscle of joint 2");
        assertThat(roles.describe(7)).isEqualTo("node 7: drives the bottom muscle of joint 4");
        assertThat(roles.describe(8)).isEqualTo("node 8: free (only feeds back)");
    }

    @Test
    void theLegendSaysWhatColourLineSquareAndNeedleMean() {
        assertThat(String.join(" ", BrainPainter.LEGEND)).contains("colour: value", "weight", "wider: stronger",
                "square: input", "needle: target angle", "bar: muscle");
    }

    @Test
    void aLargeBrainIsAMatrixOfItsWeightsWithEachNodesValueAtTheLeftOfItsRow() {
        int nodes = 28;
        int size = 400;
        double[] genes = new double[nodes * nodes];
        for (int k = 0; k < genes.length; k++) {
            genes[k] = k % 2 == 0 ? 1 : -1;
        }
        double[] values = new double[nodes];
        for (int i = 0; i < nodes; i++) {
            values[i] = i % 3 == 0 ? 1 : -1;
        }
        BufferedImage image = new BufferedImage(size, size, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new BrainPainter().paint(g, size, size, new Genome(genes), new BrainReading(values, new double[nodes]), 0);
        g.dispose();
        for (int i = 0; i < nodes; i++) {
            Point2D.Double c = BrainPainter.nodeCentre(i, nodes, size, size);
            assertThat(image.getRGB((int) c.x, (int) c.y) & 0xFFFFFF).as("node %d's value", i)
                    .isEqualTo(BrainPainter.colourOf(values[i]).getRGB() & 0xFFFFFF);
            assertThat(BrainPainter.nodeAt(c.x, c.y, nodes, size, size)).isEqualTo(i);
        }
        BrainMatrix m = BrainMatrix.of(nodes, size, size);
        // Row 0, column 0 holds gene 0 (+1): amber; column 1, gene 1 (-1): blue.
        assertThat(image.getRGB((int) (m.weightX(0) + m.cell() / 2), (int) (m.rowY(0) + m.cell() / 2)) & 0xFFFFFF)
                .isEqualTo(BrainPainter.POSITIVE.getRGB() & 0xFFFFFF);
        assertThat(image.getRGB((int) (m.weightX(1) + m.cell() / 2), (int) (m.rowY(0) + m.cell() / 2)) & 0xFFFFFF)
                .isEqualTo(BrainPainter.NEGATIVE.getRGB() & 0xFFFFFF);
        assertThat(BrainPainter.labelBoxes(nodes, size, size, 30, 12)).containsOnlyNulls();
    }

    /** From 9 nodes (the quadruped's, the starfish's) the brain is a matrix, numbered, whose cells say their weight j->i. */
    @Test
    void aBrainOfNineNodesIsAMatrixWhoseCellsAreNumberedAndFoundUnderThePointer() {
        int nodes = 9;
        int size = 240;
        assertThat(nodes).isGreaterThanOrEqualTo(BrainPainter.MATRIX_FROM_NODES);
        double[] genes = new double[nodes * nodes];
        genes[3 * nodes + 7] = -1;
        genes[0] = 1;
        BufferedImage image = new BufferedImage(size, size, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new BrainPainter().paint(g, size, size, new Genome(genes), BrainReading.NONE, 0);
        g.dispose();
        BrainMatrix m = BrainMatrix.of(nodes, size, size);
        double x = m.weightX(7) + m.cell() / 2;
        double y = m.rowY(3) + m.cell() / 2;
        assertThat(BrainPainter.weightAt(x, y, nodes, size, size)).hasValueSatisfying(w ->
                assertThat(w).containsExactly(3, 7));
        assertThat(image.getRGB((int) x, (int) y) & 0xFFFFFF).isEqualTo(BrainPainter.NEGATIVE.getRGB() & 0xFFFFFF);
        // The numbers above the columns and left of the rows are drawn in the label's colour.
        int labelled = 0;
        for (int px = (int) m.weightX(0); px < m.weightX(nodes); px++) {
            for (int py = (int) (m.top() - BrainMatrix.NUMBER_HEIGHT); py < m.top(); py++) {
                labelled += (image.getRGB(px, py) & 0xFFFFFF) == (BrainPainter.BACKGROUND.getRGB() & 0xFFFFFF) ? 0 : 1;
            }
        }
        assertThat(labelled).as("pixels of column numbers").isGreaterThan(nodes * 3);
        int rowNumbers = 0;
        for (int px = (int) m.x0(); px < m.inputX(); px++) {
            for (int py = (int) m.rowY(0); py < m.rowY(nodes); py++) {
                rowNumbers += (image.getRGB(px, py) & 0xFFFFFF) == (BrainPainter.BACKGROUND.getRGB() & 0xFFFFFF) ? 0 : 1;
            }
        }
        assertThat(rowNumbers).as("pixels of row numbers").isGreaterThan(nodes * 3);
        assertThat(BrainPainter.weightAt(m.nodeX() + 1, y, nodes, size, size)).isEmpty();
        assertThat(BrainPainter.nodeAt(m.nodeX() + 1, y, nodes, size, size)).isEqualTo(3);
    }
}
