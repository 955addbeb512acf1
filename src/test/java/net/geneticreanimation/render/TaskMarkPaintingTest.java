package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.sim.BrainReading;
import net.geneticreanimation.sim.Habitat;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.Task;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.StraightWorm;
import org.junit.jupiter.api.Test;

/** The follow target and the jump's height mark are drawn where they are, and only for their tasks. */
class TaskMarkPaintingTest {
    /** A worm at the start (the view's left edge at x = -400 px, a scale of 1), fitness {@code fitness} so far. */
    private static ReplayFrame frame(Task task, double fitness, double targetXPx) {
        return new ReplayFrame("marks", StraightWorm.poseAt(0), BodyDefinition.segmentXPx(BodyDefinition.WORM.tracked()), 100,
                4000, fitness, false, false, Double.NaN, 0.02, BrainReading.NONE,
                new ReplayFrame.Effectors(JointKind.ORIGINAL, 1, Habitat.ORIGINAL, task), BodyDefinition.chain(5),
                targetXPx);
    }

    @Test
    void theFollowTargetStandsOnTheGroundAtItsX() {
        BufferedImage image = WorldPainterTest.paint(frame(Task.FOLLOW, 0, 100));
        // x = 100 px is image x 500; the ground's top at 190 px, the light 60 px above it.
        assertThat(Pixels.count(image, new Rectangle(490, 120, 21, 20), TaskMarkPainter.MARK, 30))
                .as("the light").isGreaterThan(20);
        assertThat(Pixels.count(image, new Rectangle(200, 0, 250, 180), TaskMarkPainter.MARK, 30))
                .as("mark colour away from the target").isZero();
    }

    @Test
    void theJumpsHeightIsMarkedAboveTheGroundUnderTheWorm() {
        BufferedImage image = WorldPainterTest.paint(frame(Task.JUMP, 40, Double.NaN));
        // The worm's centre is at x = -300 px (image 100); the mark 40 px above the ground's top: image y 150.
        assertThat(Pixels.count(image, new Rectangle(60, 148, 80, 5), TaskMarkPainter.MARK, 30))
                .as("the height mark").isGreaterThan(20);
    }

    @Test
    void distanceHasNoMarks() {
        BufferedImage distance = WorldPainterTest.paint(frame(Task.DISTANCE, 40, Double.NaN));
        assertThat(Pixels.count(distance, new Rectangle(0, 0, 800, 250), TaskMarkPainter.MARK, 30)).isZero();
    }
}
