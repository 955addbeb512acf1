package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Pose;
import org.junit.jupiter.api.Test;

/** The leaping gait on worms posed by hand: flights of the whole body, counted by the lowest part centre's height. */
class LeapingGaitTest {
    private static final double GROUND = PixelScale.GROUND_TOP_PX;

    /** Five flat segments whose centres are {@code centreHeight} px above the ground. */
    private static Pose flat(double centreHeight) {
        double[] ys = new double[5];
        Arrays.fill(ys, GROUND - centreHeight);
        return new Pose(new double[] {-360, -330, -300, -270, -240}, ys, new double[5]);
    }

    /** After the settling steps lying still: flights of {@code flight} steps to a centre height of {@code top}, each then landing. */
    private static Gait leaping(double top, int flights, int flight) {
        Gait gait = new Gait();
        for (int i = 0; i < Gait.SETTLING_STEPS; i++) {
            gait.observe(flat(5));
        }
        for (int k = 0; k < flights; k++) {
            for (int i = 0; i < flight; i++) {
                gait.observe(flat(top));
            }
            for (int i = 0; i < 20; i++) {
                gait.observe(flat(5));
            }
        }
        return gait;
    }

    @Test
    void aFlightLiftingTheLowestCentreTheLeapHeightIsOneLeapAndMakesALeaper() {
        Gait gait = leaping(Gait.LEAP_HEIGHT_PX + 2, Gait.LEAPS, 6);
        assertThat(gait.settledLeaps()).isEqualTo(Gait.LEAPS);
        assertThat(gait.settledAirborneShare()).isPositive();
        assertThat(gait.name()).isEqualTo("leaping");
    }

    @Test
    void flightsBelowTheLeapHeightAreNoLeaps() {
        Gait gait = leaping(Gait.LEAP_HEIGHT_PX - 1, 10, 6);
        assertThat(gait.settledAirborneShare()).as("airborne, every corner up").isPositive();
        assertThat(gait.settledLeaps()).isZero();
        assertThat(gait.name()).isEqualTo("twitching");
    }

    @Test
    void aLeapDuringTheStartIsLeftOut() {
        Gait gait = new Gait();
        for (int i = 0; i < 10; i++) {
            gait.observe(flat(Gait.LEAP_HEIGHT_PX + 10));
        }
        for (int i = 0; i < Gait.SETTLING_STEPS; i++) {
            gait.observe(flat(5));
        }
        assertThat(gait.settledLeaps()).isZero();
        assertThat(gait.name()).isEqualTo("twitching");
    }

    @Test
    void aRollerThatLeapsIsARollerStill() {
        Gait gait = leaping(Gait.LEAP_HEIGHT_PX + 5, 3, 4);
        for (int i = 0; i <= 100; i++) {
            double angle = 2 * Math.PI * i / 100;
            double halfExtent = 10 * Math.abs(Math.sin(angle)) + 5 * Math.abs(Math.cos(angle));
            double[] ys = new double[5];
            Arrays.fill(ys, GROUND - halfExtent);
            double[] angles = new double[5];
            Arrays.fill(angles, angle);
            gait.observe(new Pose(new double[] {-360, -330, -300, -270, -240}, ys, angles));
        }
        assertThat(gait.settledLeaps()).isEqualTo(3);
        assertThat(gait.name()).isEqualTo("hop-rolling");
    }
}
