package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.Optional;
import org.jbox2d.common.Vec2;
import org.junit.jupiter.api.Test;

/** {@code joint=servo} on two real segments: it bends the gap to the rest angle, within its limits, turning nothing overall. */
class ServoTest {
    private static final Servo SERVO = new Servo(5, 785.3981633974483);

    @Test
    void theMotorSpeedIsTheGainTimesTheErrorAndZeroForAnythingNotFinite() {
        assertThat(SERVO.motorSpeed(0.3, 0.1)).isCloseTo(1.0f, within(1e-6f));
        assertThat(SERVO.motorSpeed(-0.2, 0.2)).isCloseTo(-2.0f, within(1e-6f));
        assertThat(SERVO.motorSpeed(0.5, 0.5)).isZero();
        assertThat(SERVO.motorSpeed(Double.NaN, 0)).isZero();
        assertThat(SERVO.motorSpeed(0, Double.POSITIVE_INFINITY)).isZero();
    }

    @Test
    void aGainOrTorqueThatIsNotPositiveAndFiniteIsRefused() {
        assertThatThrownBy(() -> new Servo(0, 1)).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("gain");
        assertThatThrownBy(() -> new Servo(Double.NaN, 1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Servo(1, -1)).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("torque");
        assertThatThrownBy(() -> new Servo(1, Double.POSITIVE_INFINITY)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void theSettingsGiveTheGainAndTheTorqueCapTimesTheStrength() {
        Servo servo = Servo.of(DriveSettings.defaults().with(Servo.GAIN, 7), 2, 1 / 60.0);

        assertThat(servo.gain()).isEqualTo(7);
        assertThat(servo.maxTorque()).isEqualTo(2 * Servo.MAX_TORQUE.defaultValue());
    }

    @Test
    void itBendsTheGapToTheRestAngleAndHoldsIt() {
        TwoSegments pair = new TwoSegments(SERVO);

        pair.hold(120, 0.4);

        assertThat(pair.bend()).isCloseTo(0.4, within(0.01));
        // The pivot at the gap's middle keeps the segments' centres a spacing apart, whatever the bend.
        assertThat(pair.centresApartPx()).isLessThan(BodyDefinition.SEGMENT_SPACING_PX + 0.5);
        assertThat(pair.joint.workJoules()).isGreaterThan(0);
    }

    @Test
    void equalAndOppositeTorquesLeaveThePairWithoutAngularMomentum() {
        TwoSegments pair = new TwoSegments(SERVO);

        for (int step = 0; step < 60; step++) {
            pair.hold(1, step % 20 < 10 ? 0.8 : -0.8);
            assertThat(pair.keepsItsAngularMomentum()).as("step %d: %s of %s", step, pair.angularMomentum(), pair.spin())
                    .isTrue();
        }
    }

    @Test
    void theGapsLimitsHoldAgainstARestAngleBeyondThem() {
        TwoSegments pair = new TwoSegments(SERVO, Optional.of(new Gap.Limits(-0.1f, 0.2f)), new Vec2(0, 0));

        // jbox2d lets a limit give by its angular slop (2 degrees) under a motor pressing on it.
        double slop = org.jbox2d.common.Settings.angularSlop + 0.005;
        pair.hold(120, 1.0);
        assertThat(pair.bend()).isCloseTo(0.2, within(slop));

        pair.hold(120, -1.0);
        assertThat(pair.bend()).isCloseTo(-0.1, within(slop));
    }

    @Test
    void aWeakTorqueCapBendsTheGapSlowly() {
        TwoSegments strong = new TwoSegments(SERVO);
        TwoSegments weak = new TwoSegments(new Servo(5, 1));

        strong.hold(10, 0.4);
        weak.hold(10, 0.4);

        assertThat(weak.bend()).isPositive().isLessThan(strong.bend() / 4);
    }
}
