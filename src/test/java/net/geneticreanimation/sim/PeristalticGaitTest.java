package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Pose;
import org.junit.jupiter.api.Test;

/**
 * The peristaltic gait from synthetic worms whose every gap length is set by hand: a length
 * wave that runs the whole worm while it travels its length forward is peristaltic; the same
 * swings all at once, too small a swing, or joints that cannot change length are not.
 */
class PeristalticGaitTest {
    private static final int STEPS = 2000;
    /** A wave's period, steps. */
    private static final int PERIOD = 60;

    /**
     * A lying five-segment worm at step {@code step}: gap i's length is 10 px plus
     * {@code amplitude} times a sine delayed {@code lagSteps} per gap from the tail, and the
     * whole worm slides {@code speed} px per step forward.
     */
    private static Pose worm(int step, double amplitude, int lagSteps, double speed) {
        double[] x = new double[5];
        double[] y = new double[5];
        boolean[] touches = new boolean[5];
        x[0] = -360 + speed * step;
        for (int i = 0; i < 5; i++) {
            y[i] = 185;
            touches[i] = true;
            if (i > 0) {
                double gap = 10 + amplitude * Math.sin(2 * Math.PI * (step - (i - 1) * lagSteps) / PERIOD);
                x[i] = x[i - 1] + BodyDefinition.SEGMENT_WIDTH_PX + gap;
            }
        }
        return new Pose(x, y, new double[5], touches);
    }

    private static Gait observe(JointKind joint, double amplitude, int lagSteps, double speed) {
        Gait gait = new Gait(net.geneticreanimation.creature.BodyDefinition.WORM, joint);
        for (int step = 0; step < STEPS; step++) {
            gait.observe(worm(step, amplitude, lagSteps, speed));
        }
        return gait;
    }

    @Test
    void aWaveOfLengthRunningTheWormWhileItTravelsIsPeristaltic() {
        Gait tailToHead = observe(JointKind.MUSCLE, 5, 10, 0.1);
        Gait headToTail = observe(JointKind.MUSCLE, 5, -10, 0.1);

        assertThat(tailToHead.lengthWaveLags()).containsExactly(10, 10, 10);
        assertThat(headToTail.lengthWaveLags()).containsExactly(-10, -10, -10);
        assertThat(tailToHead.settledLengthSwingPx()).isGreaterThan(Gait.PERISTALTIC_SWING_PX);
        assertThat(tailToHead.name()).isEqualTo("peristaltic");
        assertThat(headToTail.name()).isEqualTo("peristaltic");
        assertThat(tailToHead.toString()).contains("wave lags 10 10 10 steps");
    }

    @Test
    void gapsSwingingAllAtOnceMakeNoWave() {
        Gait together = observe(JointKind.MUSCLE, 5, 0, 0.1);

        assertThat(together.lengthWaveLags()).containsExactly(0, 0, 0);
        assertThat(together.lengthWaveTravels()).isFalse();
        assertThat(together.name()).isEqualTo("crawling");
    }

    @Test
    void aSwingBelowTheThresholdIsPlainCrawling() {
        Gait small = observe(JointKind.MUSCLE, Gait.PERISTALTIC_SWING_PX / 4, 10, 0.1);

        assertThat(small.lengthWaveTravels()).isTrue();
        assertThat(small.settledLengthSwingPx()).isLessThan(Gait.PERISTALTIC_SWING_PX);
        assertThat(small.name()).isEqualTo("crawling");
    }

    @Test
    void aWaveWithoutTravelIsTwitchingAndJointsThatOnlyBendNeverCrawlPeristaltically() {
        assertThat(observe(JointKind.MUSCLE, 5, 10, 0).name()).isEqualTo("twitching");
        Gait rods = observe(JointKind.ORIGINAL, 5, 10, 0.1);
        assertThat(rods.name()).isEqualTo("crawling");
        assertThat(rods.toString()).doesNotContain("wave");
        assertThat(new Gait().name()).isEqualTo("twitching");
    }
}
