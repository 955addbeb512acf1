package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/**
 * {@code joint=muscle} on two real segments: what its outputs ask for, and what contracting and
 * relaxing its two muscles do to one gap. (A whole muscled worm in an arena: sim.MuscledWormTest.)
 */
class MuscleTest {
    private static final Muscle MUSCLE = new Muscle(Muscle.STRENGTH.defaultValue());
    private static final double START_APART_PX = BodyDefinition.SEGMENT_SPACING_PX;

    @Test
    void anOutputAsksForARestLengthFromRelaxedToFullyContracted() {
        assertThat(MUSCLE.target(-1)).isEqualTo(Muscle.MAX_LENGTH_PX);
        assertThat(MUSCLE.target(0)).isEqualTo(Muscle.START_LENGTH_PX).isEqualTo(10);
        assertThat(MUSCLE.target(1)).isEqualTo(Muscle.MIN_LENGTH_PX);
        assertThat(MUSCLE.initialCommand()).isEqualTo(Muscle.START_LENGTH_PX);
        assertThat(MUSCLE.outputsPerGap()).isEqualTo(2);
    }

    @Test
    void theRestLengthMovesAtMostOneTwentiethOfItsRangePerStep() {
        assertThat(MUSCLE.nextCommand(10, 2)).isCloseTo(10 - Muscle.MAX_REST_LENGTH_STEP_PX, within(1e-12));
        assertThat(MUSCLE.nextCommand(10, 18)).isCloseTo(10 + Muscle.MAX_REST_LENGTH_STEP_PX, within(1e-12));
        assertThat(MUSCLE.nextCommand(10, 10.1)).isCloseTo(10.1, within(1e-12));
        double length = Muscle.MAX_LENGTH_PX;
        for (int step = 0; step < 20; step++) {
            length = MUSCLE.nextCommand(length, Muscle.MIN_LENGTH_PX);
        }
        assertThat(length).isCloseTo(Muscle.MIN_LENGTH_PX, within(1e-9));
    }

    @Test
    void aForceCapThatIsNotPositiveAndFiniteIsRefusedAndTheSettingsScaleIt() {
        assertThatThrownBy(() -> new Muscle(0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("muscle force");
        assertThatThrownBy(() -> new Muscle(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
        assertThat(Muscle.of(DriveSettings.defaults(), 3, 1 / 60.0).maxForce())
                .isEqualTo(3 * Muscle.STRENGTH.defaultValue());
    }

    @Test
    void musclesAtTheirStartingLengthHoldTheGapStill() {
        TwoSegments pair = new TwoSegments(MUSCLE);

        pair.hold(60, Muscle.START_LENGTH_PX, Muscle.START_LENGTH_PX);

        assertThat(pair.centresApartPx()).isCloseTo(START_APART_PX, within(0.05));
        assertThat(pair.bend()).isCloseTo(0, within(1e-4));
    }

    @Test
    void contractingBothShortensTheGapAndRelaxingBothLengthensItUpToItsLongest() {
        TwoSegments contracted = new TwoSegments(MUSCLE);
        TwoSegments relaxed = new TwoSegments(MUSCLE);

        contracted.hold(120, Muscle.MIN_LENGTH_PX, Muscle.MIN_LENGTH_PX);
        relaxed.hold(120, Muscle.MAX_LENGTH_PX + 10, Muscle.MAX_LENGTH_PX + 10);

        assertThat(contracted.centresApartPx()).isLessThan(START_APART_PX - 5);
        assertThat(contracted.bend()).isCloseTo(0, within(0.01));
        // Pushed beyond its longest, the gap stops at the rope: a segment plus the longest gap apart.
        assertThat(relaxed.centresApartPx()).isGreaterThan(START_APART_PX + 5)
                .isLessThan(BodyDefinition.SEGMENT_WIDTH_PX + Muscle.MAX_LENGTH_PX + 0.5);
        assertThat(contracted.joint.workJoules()).isGreaterThan(0);
    }

    @Test
    void contractingTheTopMuscleTurnsTheRightSegmentsFrontUpAndTheBottomOneDown() {
        TwoSegments top = new TwoSegments(MUSCLE);
        TwoSegments bottom = new TwoSegments(MUSCLE);

        top.hold(60, Muscle.MIN_LENGTH_PX, Muscle.MAX_LENGTH_PX);
        bottom.hold(60, Muscle.MAX_LENGTH_PX, Muscle.MIN_LENGTH_PX);

        assertThat(top.bend()).isGreaterThan(0.2);
        assertThat(bottom.bend()).isCloseTo(-top.bend(), within(1e-3));
    }

    @Test
    void equalAndOppositeForcesLeaveThePairWithoutAngularMomentum() {
        TwoSegments pair = new TwoSegments(MUSCLE);

        double fastest = 0;
        double largest = 0;
        for (int step = 0; step < 60; step++) {
            pair.hold(1, Muscle.MIN_LENGTH_PX, Muscle.MAX_LENGTH_PX);
            fastest = Math.max(fastest, pair.spin());
            largest = Math.max(largest, Math.abs(pair.angularMomentum()));
        }

        // The wheel and rope joints' position corrections cost about a hundredth of the fastest turning.
        assertThat(fastest).isPositive();
        assertThat(largest).isLessThan(0.03 * fastest);
    }

}
