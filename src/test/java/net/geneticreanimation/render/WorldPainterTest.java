package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.sim.ReplayTrackTest;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.StraightWorm;
import org.junit.jupiter.api.Test;

/** The painter draws into images, with no display: pixels say what it drew where. */
class WorldPainterTest {
    private static final int WIDTH = 800;
    private static final int HEIGHT = 250;

    /** {@code frame} painted by the default painter into an 800 x 250 image. */
    static BufferedImage paint(ReplayFrame frame) {
        BufferedImage image = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, frame);
        g.dispose();
        return image;
    }

    private static ReplayFrame frameAt(double shiftXPx) {
        return new ReplayFrame("test", StraightWorm.poseAt(shiftXPx), BodyDefinition.segmentXPx(BodyDefinition.WORM.tracked()), 10, 100,
                shiftXPx, false, false, Double.NaN, 0.02);
    }

    @Test
    void theWormIsDrawnInTheOriginalsColoursWhereItLies() throws InterruptedException {
        ReplayTrack track = new ReplayTrack("start", ReplayTrackTest.genome(2), ReplayTrackTest.PHYSICS, Blueprint.ORIGINAL, 1, Double.NaN);
        track.simulate();

        BufferedImage image = paint(track.frame(0));

        // At the start the view's left edge is x = -400 px at a scale of 1: segment i's centre
        // is at image (30 i + 40, 170), a 20 x 10 box.
        for (int i = 0; i < BodyDefinition.WORM.partCount(); i++) {
            int centreX = (int) BodyDefinition.segmentXPx(i) + 400;
            assertThat(Pixels.near(image.getRGB(centreX, 170), WorldPainter.WORM_FILL, 3))
                    .as("fill of segment %d", i).isTrue();
            Rectangle segment = new Rectangle(centreX - 11, 170 - 6, 23, 13);
            assertThat(Pixels.count(image, segment, WorldPainter.WORM_OUTLINE, 40))
                    .as("outline of segment %d", i).isGreaterThan(20);
        }
        assertThat(Pixels.count(image, new Rectangle(200, 0, 600, 150), WorldPainter.WORM_OUTLINE, 40))
                .as("worm colour away from the worm").isZero();
    }

    @Test
    void theGroundTheWallAndTheSkyHaveTheOriginalsColours() {
        BufferedImage image = paint(frameAt(0));

        assertThat(image.getRGB(400, 100) & 0xFFFFFF).isEqualTo(WorldPainter.BACKGROUND.getRGB() & 0xFFFFFF);
        assertThat(image.getRGB(600, 230) & 0xFFFFFF).isEqualTo(WorldPainter.GROUND_FILL.getRGB() & 0xFFFFFF);
        assertThat(Pixels.count(image, new Rectangle(0, 189, WIDTH, 3), WorldPainter.GROUND_OUTLINE, 30))
                .as("the ground's top edge").isGreaterThan(WIDTH / 2);
        // The wall's right half (x -400..-390 px) is at the left edge, from y = -110 to 190.
        assertThat(image.getRGB(5, 100) & 0xFFFFFF).isEqualTo(WorldPainter.GROUND_FILL.getRGB() & 0xFFFFFF);
    }

    @Test
    void theViewFollowsAWormFarToTheRight() {
        BufferedImage image = paint(frameAt(5000));

        Rectangle middle = new Rectangle(WIDTH / 2 - 100, 150, 200, 40);
        assertThat(Pixels.count(image, middle, WorldPainter.WORM_OUTLINE, 40)).isGreaterThan(100);
        assertThat(image.getRGB(5, 100) & 0xFFFFFF).as("the wall is out of view")
                .isEqualTo(WorldPainter.BACKGROUND.getRGB() & 0xFFFFFF);
    }

    @Test
    void theFitnessSoFarIsWrittenInTheTopRightCorner() {
        BufferedImage image = paint(frameAt(0));

        Color text = WorldPainter.TEXT;
        assertThat(Pixels.count(image, new Rectangle(WIDTH - 200, 0, 200, 40), text, 60)).isGreaterThan(30);
        assertThat(Pixels.count(image, new Rectangle(WIDTH / 2 - 100, 0, 200, 40), text, 60)).isZero();
    }

    private static BufferedImage paint(ReplayFrame frame, WorldPainter painter) {
        BufferedImage image = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        painter.paint(g, WIDTH, HEIGHT, frame);
        g.dispose();
        return image;
    }

    /** {@code segments} segments lying in a row; those marked touch the ground. */
    private static ReplayFrame lyingRow(int segments, boolean... touching) {
        double[] x = new double[segments];
        double[] y = new double[segments];
        boolean[] touches = new boolean[segments];
        for (int i = 0; i < segments; i++) {
            x[i] = BodyDefinition.segmentXPx(i);
            y[i] = BodyDefinition.WORM_Y_PX;
            touches[i] = i < touching.length && touching[i];
        }
        return new ReplayFrame("row", new Pose(x, y, new double[segments], touches), BodyDefinition.segmentXPx(segments - 1),
                10, 100, 0, false, false, Double.NaN, 0.02);
    }

    @Test
    void theWindowsPainterFillsASegmentTouchingTheGroundLighter() {
        ReplayFrame frame = lyingRow(5, true, false, false, false, true);

        BufferedImage shown = paint(frame, new WorldPainter(WorldPainter.ORIGINAL_VIEW_HEIGHT_PX, true));
        BufferedImage plain = paint(frame, new WorldPainter());

        int[] centres = {40, 70, 100, 130, 160};
        boolean[] touching = {true, false, false, false, true};
        for (int i = 0; i < 5; i++) {
            Color expected = touching[i] ? WorldPainter.CONTACT_FILL : WorldPainter.WORM_FILL;
            assertThat(Pixels.near(shown.getRGB(centres[i], 170), expected, 3)).as("segment %d shown", i).isTrue();
            assertThat(Pixels.near(plain.getRGB(centres[i], 170), WorldPainter.WORM_FILL, 3))
                    .as("segment %d in a picture", i).isTrue();
        }
    }

    @Test
    void everySegmentOfALongWormIsDrawn() {
        BufferedImage image = paint(lyingRow(BodyDefinition.MAX_SEGMENTS), new WorldPainter());

        // The view's left edge stays at x = -400 px: the front segment, at x = -30 px, is at 370.
        for (int i = 0; i < BodyDefinition.MAX_SEGMENTS; i++) {
            int centreX = (int) BodyDefinition.segmentXPx(i) + 400;
            assertThat(Pixels.near(image.getRGB(centreX, 170), WorldPainter.WORM_FILL, 3)).as("segment %d", i).isTrue();
        }
    }
}
