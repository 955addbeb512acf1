package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class ReplaySpeedTest {
    @Test
    void oneTimesIsTheOriginalsEightStepsPerFrameAtSixtyFramesASecond() {
        assertThat(ReplaySpeed.NORMAL.stepsPerFrame()).isEqualTo(8);
        assertThat(ReplaySpeed.FRAMES_PER_SECOND).isEqualTo(60);
        assertThat(ReplaySpeed.QUARTER.stepsPerFrame() * 4).isEqualTo(ReplaySpeed.NORMAL.stepsPerFrame());
        assertThat(ReplaySpeed.QUADRUPLE.stepsPerFrame()).isEqualTo(4 * ReplaySpeed.NORMAL.stepsPerFrame());
    }

    @Test
    void sixtyFramesLastOneSecond() {
        int total = 0;
        for (int frame = 0; frame < ReplaySpeed.FRAMES_PER_SECOND; frame++) {
            total += ReplayPlayer.frameDelayMs(frame);
        }
        assertThat(total).isEqualTo(1000);
    }

    @Test
    void aFrameMovesOnByTheSpeedsStepsButNotPastWhatIsSimulated() {
        assertThat(ReplayPlayer.nextStep(0, ReplaySpeed.NORMAL, 4001)).isEqualTo(8);
        assertThat(ReplayPlayer.nextStep(100, ReplaySpeed.HALF, 4001)).isEqualTo(104);
        assertThat(ReplayPlayer.nextStep(3996, ReplaySpeed.NORMAL, 4001)).isEqualTo(4000);
        assertThat(ReplayPlayer.nextStep(10, ReplaySpeed.SIXTEEN, 50)).isEqualTo(49);
    }

    @Test
    void theFastestShowsTheNewestSimulatedStep() {
        assertThat(ReplayPlayer.nextStep(0, ReplaySpeed.FASTEST, 1234)).isEqualTo(1233);
        assertThat(ReplayPlayer.nextStep(Integer.MAX_VALUE - 1, ReplaySpeed.FASTEST, 5)).isEqualTo(4);
    }

    @Test
    void fasterAndSlowerStopAtTheEnds() {
        assertThat(ReplaySpeed.FASTEST.faster()).isEqualTo(ReplaySpeed.FASTEST);
        assertThat(ReplaySpeed.QUARTER.slower()).isEqualTo(ReplaySpeed.QUARTER);
        assertThat(ReplaySpeed.NORMAL.faster()).isEqualTo(ReplaySpeed.DOUBLE);
    }
}
