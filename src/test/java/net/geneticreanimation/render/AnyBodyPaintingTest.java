package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyDefinition.Joint;
import net.geneticreanimation.creature.BodyDefinition.Part;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.BrainReading;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.StraightWorm;
import org.junit.jupiter.api.Test;

/**
 * A body other than the worm, read back from the pixels: each part a box of its own size and
 * angle, each joint where its parts carry it, a muscle where a muscle drives, the tracked part
 * dotted; and its brain's nodes named by its joints. At the start the view's left edge is
 * x = −400 px and its top y = 0 at a scale of 1: world (x, y) is image (x + 400, y).
 */
class AnyBodyPaintingTest {
    /**
     * A torso, a head joined by muscles (the neck) and a tail turned 0.5 rad joined by a servo
     * (the hip); the head is tracked.
     */
    static final BodyDefinition THREE = new BodyDefinition("three", List.of(
            new Part("torso", 60, 12, -250, 150, 0, 1),
            new Part("head", 20, 10, -205, 150, 0, 1),
            new Part("tail", 30, 8, -296, 162, 0.5, 1)), List.of(
            new Joint("neck", 0, 1, -217.5, 150, Optional.of(JointKind.MUSCLE), Optional.empty()),
            new Joint("hip", 0, 2, -282, 154, Optional.of(JointKind.SERVO), Optional.empty())), 1);

    /** {@link #THREE} turned by {@code turn} radians about the torso's centre, lying on nothing. */
    private static ReplayFrame turned(double turn) {
        return new ReplayFrame("three", pose(turn), THREE.part(0).xPx(), 10, 100, 0, false, false, Double.NaN, 0.02,
                BrainReading.NONE, ReplayFrame.Effectors.ORIGINAL, THREE);
    }

    private static Pose pose(double turn) {
        int n = THREE.partCount();
        double[] x = new double[n];
        double[] y = new double[n];
        double[] angle = new double[n];
        for (int i = 0; i < n; i++) {
            double[] p = turnedPoint(THREE.part(i).xPx(), THREE.part(i).yPx(), turn);
            x[i] = p[0];
            y[i] = p[1];
            angle[i] = THREE.part(i).angle() + turn;
        }
        return new Pose(x, y, angle);
    }

    /** The start point (x, y) turned by {@code turn} about the torso's centre, world px. */
    private static double[] turnedPoint(double x, double y, double turn) {
        double cx = THREE.part(0).xPx();
        double cy = THREE.part(0).yPx();
        double c = Math.cos(turn);
        double s = Math.sin(turn);
        return new double[] {cx + c * (x - cx) - s * (y - cy), cy + s * (x - cx) + c * (y - cy)};
    }

    /** The image pixel of the world point {@code (alongPx, acrossPx)} in part i's frame in {@code pose}. */
    private static int rgbOnPart(BufferedImage image, Pose pose, int i, double alongPx, double acrossPx) {
        double c = Math.cos(pose.angle(i));
        double s = Math.sin(pose.angle(i));
        double x = pose.x(i) + c * alongPx - s * acrossPx;
        double y = pose.y(i) + s * alongPx + c * acrossPx;
        return image.getRGB((int) Math.round(x + 400), (int) Math.round(y));
    }

    @Test
    void everyPartIsItsOwnBoxAtItsOwnAngle() {
        for (double turn : new double[] {0, 0.4}) {
            ReplayFrame frame = turned(turn);
            BufferedImage image = WorldPainterTest.paint(frame);
            for (int i = 0; i < THREE.partCount(); i++) {
                double w = THREE.part(i).widthPx() / 4;
                double h = THREE.part(i).heightPx() / 4;
                for (double[] at : new double[][] {{-w, -h}, {w, -h}, {w, h}, {-w, h}}) {
                    assertThat(Pixels.near(rgbOnPart(image, frame.pose(), i, at[0], at[1]), WorldPainter.WORM_FILL, 3))
                            .as("turn %s, part %s at (%s, %s) of its frame", turn, THREE.part(i).name(), at[0], at[1])
                            .isTrue();
                }
            }
            // A point of the tail's box had it lain unturned, outside the turned one (8 px below its axis).
            assertThat(Pixels.near(rgbOnPart(image, frame.pose(), 2, -9.1, 8.4), WorldPainter.BACKGROUND, 3))
                    .as("turn %s: beside the turned tail", turn).isTrue();
        }
    }

    @Test
    void theTrackedPartIsDottedAndTheWormIsNot() {
        BufferedImage image = WorldPainterTest.paint(turned(0));
        BufferedImage worm = WorldPainterTest.paint(new ReplayFrame("worm", StraightWorm.poseAt(0), -240, 10, 100, 0,
                false, false, Double.NaN, 0.02));

        Rectangle head = new Rectangle(195 - 2, 150 - 2, 5, 5);
        assertThat(Pixels.count(image, head, WorldPainter.TRACKED_MARK, 30)).as("the head's dot").isGreaterThan(4);
        Rectangle torso = new Rectangle(150 - 8, 150 - 3, 17, 7);
        assertThat(Pixels.count(image, torso, WorldPainter.TRACKED_MARK, 60)).as("the torso is not tracked").isZero();
        // The worm's front segment (x = -240 px) is tracked, as always, and unmarked, as always.
        assertThat(Pixels.count(worm, new Rectangle(150, 160, 20, 20), WorldPainter.TRACKED_MARK, 60)).isZero();
    }

    @Test
    void aJointIsDrawnWhereItsPartsCarryItsPoint() {
        for (double turn : new double[] {0, 0.4}) {
            BufferedImage image = WorldPainterTest.paint(turned(turn));
            double[] hip = turnedPoint(-282, 154, turn);
            Rectangle atHip = new Rectangle((int) Math.round(hip[0] + 400) - 4, (int) Math.round(hip[1]) - 4, 9, 9);
            assertThat(Pixels.count(image, atHip, WorldPainter.JOINT, 40)).as("turn %s: the hip's pin", turn)
                    .isGreaterThan(5);
        }
        // Turned 0.4 rad the hip is 13 px higher: its old place shows no pin.
        BufferedImage turned = WorldPainterTest.paint(turned(0.4));
        assertThat(Pixels.count(turned, new Rectangle(118 - 2, 154 - 1, 5, 3), WorldPainter.JOINT, 40)).isZero();
    }

    @Test
    void aMuscleJointShowsItsMusclesAndNoPin() {
        BufferedImage image = WorldPainterTest.paint(turned(0));

        // The neck's gap: the torso's front end at x = -220 px to the head's back end at -215.
        Rectangle neck = new Rectangle(180, 150 - 7, 5, 15);
        // Its muscles are 5 px long at the start: contracted by 13 of the 16 px they can.
        assertThat(Pixels.count(image, neck, WorldPainter.MUSCLE_CONTRACTED, 60)).isGreaterThan(3);
        assertThat(Pixels.count(image, neck, WorldPainter.JOINT, 10)).as("no pin in the muscles' gap").isZero();
        assertThat(Pixels.count(image, new Rectangle(100, 140, 40, 40), WorldPainter.MUSCLE_CONTRACTED, 60))
                .as("no muscle at the servo's hip").isZero();
    }

    @Test
    void theOthersOfAGenerationAreDrawnAsTheirOwnBodies() {
        ReplayFrame shown = turned(0);
        ReplayFrame other = new ReplayFrame("", pose(0.4), -250, 10, 100, 0, false, false, Double.NaN, 0.02,
                BrainReading.NONE, ReplayFrame.Effectors.ORIGINAL, THREE);
        BufferedImage alone = WorldPainterTest.paint(shown);
        BufferedImage image = new BufferedImage(800, 250, BufferedImage.TYPE_INT_RGB);
        java.awt.Graphics2D g = image.createGraphics();
        new WorldPainter().paint(g, 800, 250, shown, List.of(other));
        g.dispose();

        // The other's head, turned up with it, lies above the shown one's, where the sky was.
        double[] head = turnedPoint(-205, 150, 0.4);
        int x = (int) Math.round(head[0] + 400);
        int y = (int) Math.round(head[1]);
        assertThat(Pixels.near(alone.getRGB(x, y), WorldPainter.BACKGROUND, 3)).isTrue();
        assertThat(Pixels.near(image.getRGB(x, y), WorldPainter.BACKGROUND, 3)).as("a translucent silhouette there")
                .isFalse();
    }

    @Test
    void aMixedBodysNodesAreNamedByItsJointsAndTheirDrives() {
        NodeRoles roles = NodeRoles.of(Blueprint.builder().body(THREE).build());

        // Heights at the two joints in; the neck's two muscles, then the hip's servo out; one free node.
        assertThat(roles.nodes()).isEqualTo(4);
        assertThat(roles.describe(0)).isEqualTo("node 0: input height at joint neck, drives the top muscle of joint neck");
        assertThat(roles.describe(1)).isEqualTo("node 1: input height at joint hip, drives the bottom muscle of joint neck");
        assertThat(roles.describe(2)).isEqualTo("node 2: drives joint hip");
        assertThat(roles.describe(3)).isEqualTo("node 3: free (only feeds back)");
        assertThat(List.of(roles.jointOf(0), roles.jointOf(1), roles.jointOf(2), roles.jointOf(3)))
                .containsExactly(0, 0, 1, -1);
        assertThat(roles.drivesMuscle(1)).isTrue();
        assertThat(roles.drivesMuscle(2)).isFalse();
    }

    @Test
    void theRingOfAHoveredNodesJointIsAtThatJoint() {
        NodeRoles roles = NodeRoles.of(Blueprint.builder().body(THREE).build());
        BufferedImage image = new BufferedImage(800, 250, BufferedImage.TYPE_INT_RGB);
        java.awt.Graphics2D g = image.createGraphics();
        new WorldPainter().paint(g, 800, 250, turned(0), List.of(), 0, 0, roles.jointOf(2));
        g.dispose();

        // A ring of radius 9 px about the hip at image (118, 154); none about the neck at (182.5, 150).
        Color ring = WorldPainter.HIGHLIGHT;
        assertThat(Pixels.count(image, new Rectangle(118 - 11, 154 - 11, 23, 23), ring, 30)).isGreaterThan(20);
        assertThat(Pixels.count(image, new Rectangle(176, 138, 13, 6), ring, 30)).isZero();
    }
}
