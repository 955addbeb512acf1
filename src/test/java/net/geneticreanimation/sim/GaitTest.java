package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import net.geneticreanimation.creature.Pose;
import org.junit.jupiter.api.Test;

class GaitTest {
    /** Five flat segments with centres at height {@code y} (px, y down) and one common angle. */
    private static Pose pose(double y, double angle) {
        double[] xs = {-360, -330, -300, -270, -240};
        double[] ys = new double[5];
        double[] angles = new double[5];
        Arrays.fill(ys, y);
        Arrays.fill(angles, angle);
        return new Pose(xs, ys, angles);
    }

    /** Five segments at {@code angle}, each resting with its lowest corner on the ground's top (190 px). */
    private static Pose onGround(double angle) {
        double halfExtent = 10 * Math.abs(Math.sin(angle)) + 5 * Math.abs(Math.cos(angle));
        return pose(190 - halfExtent, angle);
    }

    @Test
    void aWormLyingOnTheGroundIsNotAirborneAndDoesNotRoll() {
        Gait gait = new Gait();
        for (int i = 0; i < 100; i++) {
            gait.observe(pose(185, 0));
        }
        assertThat(gait.airborneShare()).isZero();
        assertThat(gait.turns()).isZero();
        assertThat(gait.name()).isEqualTo("twitching");
    }

    @Test
    void travellingItsOwnLengthWithoutTurningOverIsCrawling() {
        Gait gait = new Gait();
        gait.observe(pose(185, 0));
        double[] xs = {-200, -170, -140, -110, -80};
        gait.observe(new Pose(xs, new double[] {185, 185, 185, 185, 185}, new double[5]));
        assertThat(gait.distancePx()).isEqualTo(160.0);
        assertThat(gait.name()).isEqualTo("crawling");
    }

    @Test
    void turningOverTwiceOnTheGroundIsRolling() {
        Gait gait = new Gait();
        for (int i = 0; i <= 100; i++) {
            gait.observe(onGround(4 * Math.PI * i / 100));
        }
        assertThat(gait.turns()).isCloseTo(2.0, within(1e-12));
        assertThat(gait.airborneShare()).isZero();
        assertThat(gait.name()).isEqualTo("rolling");
    }

    /** The start: the worm lies still for the settling steps. */
    private static Gait settled() {
        Gait gait = new Gait();
        for (int i = 0; i < Gait.SETTLING_STEPS; i++) {
            gait.observe(pose(185, 0));
        }
        return gait;
    }

    @Test
    void rollingWithAJumpOfTheWormsThicknessAfterTheStartIsHopRolling() {
        Gait gait = settled();
        for (int i = 0; i <= 100; i++) {
            double height = i % 10 == 0 ? 174 : 185;
            gait.observe(pose(height, 0));
        }
        for (int i = 0; i <= 100; i++) {
            gait.observe(onGround(2 * Math.PI * i / 100));
        }
        assertThat(gait.settledAirborneShare()).isCloseTo(11.0 / 202, within(1e-12));
        assertThat(gait.settledHighestJumpPx()).isCloseTo(11, within(1e-9));
        assertThat(gait.name()).isEqualTo("hop-rolling");
    }

    @Test
    void rollingWithLowHopsIsStillRolling() {
        Gait gait = settled();
        for (int i = 0; i <= 100; i++) {
            gait.observe(pose(i % 10 == 0 ? 179 : 185, 0));
        }
        for (int i = 0; i <= 100; i++) {
            gait.observe(onGround(2 * Math.PI * i / 100));
        }
        assertThat(gait.settledHighestJumpPx()).isCloseTo(6, within(1e-9));
        assertThat(gait.name()).isEqualTo("rolling");
    }

    @Test
    void theDropAtTheStartIsNoHop() {
        Gait gait = new Gait();
        gait.observe(pose(150, 0));
        for (int i = 1; i < Gait.SETTLING_STEPS; i++) {
            gait.observe(pose(185, 0));
        }
        for (int i = 0; i <= 100; i++) {
            gait.observe(onGround(2 * Math.PI * i / 100));
        }
        assertThat(gait.highestJumpPx()).isCloseTo(35, within(1e-9));
        assertThat(gait.settledHighestJumpPx()).isZero();
        assertThat(gait.name()).isEqualTo("rolling");
    }

    @Test
    void aGapFoldedFlatAfterTheStartIsTheLargestBendAndCountsAsFolded() {
        Gait gait = new Gait();
        for (int i = 0; i < Gait.SETTLING_STEPS; i++) {
            gait.observe(pose(185, 0));
        }
        // The front segment lies reversed on its neighbour (a bend of pi, written as -pi) for
        // 100 steps, then straight for 100: one gap of four is folded in half the steps.
        double[] folded = {0, 0, 0, 0, -Math.PI};
        for (int i = 0; i < 100; i++) {
            gait.observe(new Pose(new double[] {-360, -330, -300, -270, -270}, new double[] {185, 185, 185, 185, 175},
                    folded));
        }
        for (int i = 0; i < 100; i++) {
            gait.observe(pose(185, 0));
        }

        assertThat(gait.settledLargestBend()).isCloseTo(Math.PI, within(1e-12));
        assertThat(gait.settledFoldedShare()).isCloseTo(100.0 / (200 * 4), within(1e-12));
    }

    @Test
    void bendsAreMeasuredAcrossTheWrapOfTheAngle() {
        Gait gait = new Gait();
        for (int i = 0; i < Gait.SETTLING_STEPS; i++) {
            gait.observe(pose(185, 0));
        }
        // A worm that has rolled over once is straight: angles 2 pi apart bend by nothing.
        gait.observe(new Pose(new double[] {-360, -330, -300, -270, -240}, new double[] {185, 185, 185, 185, 185},
                new double[] {2 * Math.PI, 0.1, 0.1, 0.1, 0.1}));

        assertThat(gait.settledLargestBend()).isCloseTo(0.1, within(1e-12));
        assertThat(gait.settledFoldedShare()).isZero();
    }

    @Test
    void beforeTheStartIsOverNoBendIsCounted() {
        Gait gait = new Gait();
        gait.observe(new Pose(new double[] {-360, -330, -300, -270, -270}, new double[] {185, 185, 185, 185, 175},
                new double[] {0, 0, 0, 0, Math.PI}));

        assertThat(gait.settledLargestBend()).isZero();
        assertThat(gait.settledFoldedShare()).isZero();
    }
}
