package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.Optional;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.junit.jupiter.api.Test;

/** {@code joint=revolute-spring} on two real segments: its motor pushes with the original spring's torque for the error. */
class RevoluteSpringTest {
    private static final RevoluteSpring SPRING = new RevoluteSpring(JointDrive.ORIGINAL_SPRING_CONSTANT);

    private static RevoluteJoint motor(TwoSegments pair) {
        return (RevoluteJoint) pair.world.getJointList();
    }

    @Test
    void aSpringConstantThatIsNotPositiveAndFiniteIsRefused() {
        assertThatThrownBy(() -> new RevoluteSpring(0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("spring constant");
        assertThatThrownBy(() -> new RevoluteSpring(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void theMotorsTorqueCapIsTheSpringsTorqueForTheErrorAndItsSpeedPointsToTheRestAngle() {
        TwoSegments pair = new TwoSegments(SPRING);
        float k = TwoSegments.SCALE.torque(JointDrive.ORIGINAL_SPRING_CONSTANT);

        pair.joint.drive(new double[] {0.3}, 0);
        assertThat(motor(pair).getMaxMotorTorque()).isCloseTo(k * 0.3f, within(1e-6f));
        assertThat(motor(pair).getMotorSpeed()).isEqualTo(RevoluteSpring.TARGET_SPEED);

        pair.joint.drive(new double[] {-0.5}, 0);
        assertThat(motor(pair).getMaxMotorTorque()).isCloseTo(k * 0.5f, within(1e-6f));
        assertThat(motor(pair).getMotorSpeed()).isEqualTo(-RevoluteSpring.TARGET_SPEED);

        // Near a half turn the push is weak, as the original's asin made it: the error of 3 is pi - 3.
        pair.joint.drive(new double[] {3.0}, 0);
        assertThat(motor(pair).getMaxMotorTorque()).isCloseTo(k * (float) (Math.PI - 3.0), within(1e-5f));
    }

    @Test
    void aStraightGapAtRestAngleZeroGetsNoPush() {
        TwoSegments pair = new TwoSegments(SPRING);

        pair.hold(30, 0.0);

        assertThat(motor(pair).getMaxMotorTorque()).isZero();
        assertThat(pair.bend()).isZero();
        assertThat(pair.joint.workJoules()).isZero();
    }

    @Test
    void itBendsTheGapTowardsTheRestAngleWithoutTurningThePair() {
        TwoSegments pair = new TwoSegments(SPRING);

        for (int step = 0; step < 40; step++) {
            pair.hold(1, 0.5);
            assertThat(pair.keepsItsAngularMomentum()).as("step %d: %s of %s", step, pair.angularMomentum(), pair.spin())
                    .isTrue();
        }

        assertThat(pair.spin()).isPositive();
        assertThat(pair.bend()).isGreaterThan(0.1);
        assertThat(pair.joint.workJoules()).isGreaterThan(0);
    }

    @Test
    void aNonFiniteRestAngleSwitchesTheMotorOff() {
        TwoSegments pair = new TwoSegments(SPRING);
        pair.joint.drive(new double[] {0.3}, 0);

        pair.joint.drive(new double[] {Double.NaN}, 0);

        assertThat(motor(pair).getMaxMotorTorque()).isZero();
        assertThat(motor(pair).getMotorSpeed()).isZero();
    }

    @Test
    void theGapsLimitsHold() {
        TwoSegments pair = new TwoSegments(SPRING, Optional.of(new Gap.Limits(-0.1f, 0.2f)), new Vec2(0, 0));

        pair.hold(120, 1.2);

        assertThat(pair.bend()).isLessThan(0.22);
    }
}
