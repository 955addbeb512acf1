package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.jbox2d.common.Vec2;
import org.junit.jupiter.api.Test;

/** {@code joint=original} on two real segments: a rigid 10 px rod that the spring turns towards the rest angle. */
class RodSpringTest {
    private static final RodSpring SPRING = new RodSpring(JointDrive.ORIGINAL_SPRING_CONSTANT, TwoSegments.STEP);
    private static final double HALF_PX = BodyDefinition.SEGMENT_WIDTH_PX / 2;

    /** The rod from the left segment's front end to the right one's back end, as a vector in metres. */
    private static Vec2 rod(TwoSegments pair) {
        float half = TwoSegments.SCALE.length(HALF_PX);
        return pair.right.getWorldPoint(new Vec2(-half, 0)).sub(pair.left.getWorldPoint(new Vec2(half, 0)));
    }

    /** The rod's angle relative to the left segment, jbox2d's sense. */
    private static double rodAngle(TwoSegments pair) {
        Vec2 rod = rod(pair);
        return Math.atan2(rod.y, rod.x) - pair.left.getAngle();
    }

    @Test
    void aSpringConstantOrStepThatIsNotPositiveAndFiniteIsRefused() {
        assertThatThrownBy(() -> new RodSpring(-1, 0.01)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("spring constant");
        assertThatThrownBy(() -> new RodSpring(500, 0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("time step");
        assertThatThrownBy(() -> new RodSpring(500, Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void aStraightRodAtRestAngleZeroIsNotPushed() {
        TwoSegments pair = new TwoSegments(SPRING);

        pair.hold(30, 0.0);

        assertThat(pair.left.getLinearVelocity().length()).isZero();
        assertThat(pair.right.getAngularVelocity()).isZero();
        assertThat(pair.joint.workJoules()).isZero();
    }

    @Test
    void theSpringTurnsTheRodTowardsTheRestAngleAndTheRodKeepsItsLength() {
        TwoSegments pair = new TwoSegments(SPRING);
        double gapPx = BodyDefinition.SEGMENT_SPACING_PX - BodyDefinition.SEGMENT_WIDTH_PX;

        double largest = 0;
        for (int step = 0; step < 30; step++) {
            pair.hold(1, 0.3);
            largest = Math.max(largest, rodAngle(pair));
            assertThat(rod(pair).length() / TwoSegments.SCALE.metresPerPixel()).as("rod length, step %d", step)
                    .isCloseTo(gapPx, within(0.1));
        }

        assertThat(largest).isGreaterThan(0.1);
        assertThat(pair.joint.workJoules()).isGreaterThan(0);
    }

    @Test
    void theOppositeRestAngleTurnsTheRodTheOtherWay() {
        TwoSegments up = new TwoSegments(SPRING);
        TwoSegments down = new TwoSegments(SPRING);

        up.hold(10, 0.3);
        down.hold(10, -0.3);

        assertThat(rodAngle(up)).isPositive();
        assertThat(rodAngle(down)).isCloseTo(-rodAngle(up), within(1e-4));
    }

    @Test
    void unlikeTheRevoluteJointsTheRodTurnsThePairAsTheOriginalsDid() {
        TwoSegments pair = new TwoSegments(SPRING);

        pair.hold(10, 0.3);

        // The spring's two lever arms differ: what the pair gains in angular momentum no torque from outside gave it.
        assertThat(Math.abs(pair.angularMomentum())).isGreaterThan(0.1 * pair.spin()).isGreaterThan(1e-4);
        assertThat(pair.keepsItsAngularMomentum()).isFalse();
    }

    @Test
    void aRestAngleThatIsNotFiniteGivesNoPush() {
        TwoSegments pair = new TwoSegments(SPRING);
        pair.left.setAngularVelocity(0);

        pair.hold(5, Double.NaN);

        assertThat(pair.right.getLinearVelocity().length()).isZero();
        assertThat(Double.isFinite(pair.right.getAngle())).isTrue();
    }
}
