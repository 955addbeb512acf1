package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Muscle;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.testing.Pixels;
import org.junit.jupiter.api.Test;

/**
 * Muscles and bristles as the window and GIFs draw them, read back from the pixels: a muscle's
 * contraction shows in its colour, bristles show only where a segment touches the ground and
 * lean the way the harder friction is.
 */
class EffectorsPaintingTest {
    /** Where the worm lies: segment i's centre at image x 40 + i * spacing at a scale of 1. */
    private static final int Y = 170;

    /** Five segments in a row {@code gapPx} apart, face to face, all touching the ground. */
    private static ReplayFrame row(double gapPx, JointKind joint, double setae) {
        int segments = 5;
        double[] x = new double[segments];
        double[] y = new double[segments];
        boolean[] touches = new boolean[segments];
        for (int i = 0; i < segments; i++) {
            x[i] = BodyDefinition.segmentXPx(0) + i * (BodyDefinition.SEGMENT_WIDTH_PX + gapPx);
            y[i] = Y;
            touches[i] = i != 2;
        }
        return new ReplayFrame("row", new Pose(x, y, new double[segments], touches), x[0], 10, 100, 0, false, false,
                Double.NaN, 0.02, net.geneticreanimation.sim.BrainReading.NONE,
                new ReplayFrame.Effectors(joint, setae));
    }

    /** The first gap, between segment 0's head end and segment 1's tail end, a little taller than the worm. */
    private static Rectangle firstGap(double gapPx) {
        int from = (int) (BodyDefinition.segmentXPx(0) + 400 + BodyDefinition.SEGMENT_WIDTH_PX / 2);
        return new Rectangle(from, Y - 8, (int) Math.ceil(gapPx), 17);
    }

    @Test
    void aContractedMuscleIsRedAndARelaxedOnePale() {
        BufferedImage contracted = WorldPainterTest.paint(row(Muscle.MIN_LENGTH_PX, JointKind.MUSCLE, 1));
        BufferedImage relaxed = WorldPainterTest.paint(row(Muscle.MAX_LENGTH_PX, JointKind.MUSCLE, 1));

        Rectangle shortGap = firstGap(Muscle.MIN_LENGTH_PX);
        Rectangle longGap = firstGap(Muscle.MAX_LENGTH_PX);
        assertThat(Pixels.count(contracted, shortGap, WorldPainter.MUSCLE_CONTRACTED, 30)).isGreaterThan(3);
        assertThat(Pixels.count(relaxed, longGap, WorldPainter.MUSCLE_RELAXED, 30)).isGreaterThan(10);
        assertThat(Pixels.count(relaxed, longGap, WorldPainter.MUSCLE_CONTRACTED, 60)).isZero();
        assertThat(Pixels.count(contracted, WorldPainter.JOINT, 10)).as("no pins between muscles").isZero();
    }

    @Test
    void theOtherJointsKeepTheirPinsAndHaveNoMuscles() {
        BufferedImage pinned = WorldPainterTest.paint(row(10, JointKind.ORIGINAL, 1));

        assertThat(Pixels.count(pinned, firstGap(10), WorldPainter.JOINT, 10)).isGreaterThan(5);
        assertThat(Pixels.count(pinned, WorldPainter.MUSCLE_RELAXED, 20)).isZero();
        assertThat(Pixels.count(pinned, WorldPainter.MUSCLE_CONTRACTED, 60)).isZero();
    }

    /** The bristle pixels under segment {@code i} (the strip below its bottom edge). */
    private static Rectangle under(int i) {
        int centre = (int) (BodyDefinition.segmentXPx(0) + 400 + i * (BodyDefinition.SEGMENT_WIDTH_PX + 10));
        return new Rectangle(centre - 16, Y + 5, 32, 8);
    }

    @Test
    void bristlesShowUnderTheSegmentsOnTheGroundOnly() {
        BufferedImage bristly = WorldPainterTest.paint(row(10, JointKind.ORIGINAL, 10));
        BufferedImage smooth = WorldPainterTest.paint(row(10, JointKind.ORIGINAL, 1));

        assertThat(Pixels.count(bristly, under(0), WorldPainter.BRISTLE, 60)).isGreaterThan(3);
        assertThat(Pixels.count(bristly, under(2), WorldPainter.BRISTLE, 40)).as("segment 2 is in the air").isZero();
        assertThat(Pixels.count(smooth, WorldPainter.BRISTLE, 40)).as("setae 1: no bristles").isZero();
    }

    @Test
    void bristlesLeanTowardsTheTailWhenSlidingTailwardsIsHarder() {
        double rearPointing = meanBristleX(WorldPainterTest.paint(row(10, JointKind.MUSCLE, 10)), 0);
        double forePointing = meanBristleX(WorldPainterTest.paint(row(10, JointKind.MUSCLE, 0.1)), 0);

        double centre = BodyDefinition.segmentXPx(0) + 400;
        assertThat(rearPointing).isLessThan(centre - 0.5);
        assertThat(forePointing).isGreaterThan(centre + 0.5);
    }

    private static double meanBristleX(BufferedImage image, int segment) {
        Rectangle area = under(segment);
        double sum = 0;
        int count = 0;
        for (int y = area.y + 1; y < area.y + area.height; y++) {
            for (int x = area.x; x < area.x + area.width; x++) {
                if (Pixels.near(image.getRGB(x, y), WorldPainter.BRISTLE, 60)) {
                    sum += x;
                    count++;
                }
            }
        }
        assertThat(count).isGreaterThan(3);
        return sum / count;
    }

    /**
     * Pixels of the needle's colour in a band across node 0's middle, of a muscle brain with every
     * node at {@code value}: a 3-segment worm's, whose 5 nodes are drawn on a ring (the 5-segment
     * muscle worm's 9 are a matrix).
     */
    private static int barPixels(double value) {
        Blueprint muscled = Blueprint.ORIGINAL.withBody(net.geneticreanimation.creature.BodyDefinition.chain(3))
                .forJoint(JointKind.MUSCLE);
        assertThat(muscled.brain().nodes()).isLessThan(BrainPainter.MATRIX_FROM_NODES);
        int nodes = muscled.brain().nodes();
        double[] values = new double[nodes];
        java.util.Arrays.fill(values, value);
        BufferedImage image = new BufferedImage(240, 240, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        net.geneticreanimation.evolution.Genome genome = new net.geneticreanimation.evolution.Genome(
                new double[muscled.genomeLength()]);
        BrainPainter painter = new BrainPainter();
        painter.paintWeights(g, 240, 240, genome);
        painter.paintState(g, 240, 240, genome, new net.geneticreanimation.sim.BrainReading(values, new double[nodes]),
                NodeRoles.of(muscled));
        g.dispose();
        java.awt.geom.Point2D.Double c = BrainPainter.nodeCentre(0, nodes, 240, 240);
        return Pixels.count(image, new Rectangle((int) c.x - 12, (int) c.y - 1, 25, 3), new java.awt.Color(235, 237, 245),
                40);
    }

    @Test
    void aMuscleNodeShowsTheRestLengthItAsksForAsABar() {
        // The band also crosses the node's outline: count what the bar adds to it.
        int contracted = barPixels(1);
        assertThat(barPixels(-1) - contracted).as("relaxed: the longest bar").isGreaterThan(8);
        assertThat(barPixels(0)).as("half way").isStrictlyBetween(contracted, barPixels(-1));
    }

    @Test
    void aMuscleNodeRingsTheJointItsPairDrives() {
        NodeRoles muscles = NodeRoles.of(Blueprint.ORIGINAL.forJoint(JointKind.MUSCLE));
        NodeRoles rods = NodeRoles.of(Blueprint.ORIGINAL);

        assertThat(muscles.jointOf(0)).isZero();
        assertThat(muscles.jointOf(3)).isEqualTo(1);
        assertThat(muscles.jointOf(7)).isEqualTo(3);
        assertThat(muscles.jointOf(8)).as("the free node").isEqualTo(-1);
        assertThat(rods.jointOf(2)).isEqualTo(2);
        assertThat(rods.jointOf(4)).as("the free node").isEqualTo(-1);
    }
}
