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
            total += ReplayPlayer.frameDelayMs(frame, false);
        }
        assertThat(total).isEqualTo(1000);
    }

    @Test
    void aReplayOfTheOriginalsFourThousandStepsLastsAboutEightSecondsAtOneTimes() {
        assertThat(ReplayPlayer.secondsLeft(4000, 0, ReplaySpeed.NORMAL)).isEqualTo(4000 / 480.0);
        assertThat(ReplayPlayer.secondsLeft(4000, 3520, ReplaySpeed.NORMAL)).isEqualTo(1.0);
        assertThat(ReplayPlayer.secondsLeft(4000, 3520, ReplaySpeed.DOUBLE)).isEqualTo(0.5);
        assertThat(ReplayPlayer.secondsLeft(4000, 4000, ReplaySpeed.QUARTER)).isZero();
        assertThat(ReplayPlayer.secondsLeft(4000, 0, ReplaySpeed.FASTEST)).isLessThan(1e-5);
    }

    @Test
    void aFrameMovesOnByTheSpeedsStepsButNotPastWhatIsSimulated() {
        assertThat(ReplayPlayer.nextStep(0, ReplaySpeed.NORMAL, false, 4001)).isEqualTo(8);
        assertThat(ReplayPlayer.nextStep(100, ReplaySpeed.HALF, false, 4001)).isEqualTo(104);
        assertThat(ReplayPlayer.nextStep(3996, ReplaySpeed.NORMAL, false, 4001)).isEqualTo(4000);
        assertThat(ReplayPlayer.nextStep(10, ReplaySpeed.SIXTEEN, false, 50)).isEqualTo(49);
    }

    @Test
    void atTheRunsFrameRateEachSpeedKeepsItsPace() {
        int total = 0;
        int step = 0;
        for (int frame = 0; frame < ReplayPlayer.RUN_FRAMES_PER_SECOND; frame++) {
            total += ReplayPlayer.frameDelayMs(frame, true);
            step = ReplayPlayer.nextStep(step, ReplaySpeed.NORMAL, true, 4001);
        }
        assertThat(total).isEqualTo(1000);
        assertThat(step).isEqualTo(ReplaySpeed.NORMAL.stepsPerFrame() * ReplaySpeed.FRAMES_PER_SECOND);
        assertThat(ReplayPlayer.nextStep(3990, ReplaySpeed.NORMAL, true, 4001)).isEqualTo(4000);
        for (ReplaySpeed speed : ReplaySpeed.values()) {
            if (speed != ReplaySpeed.FASTEST) {
                assertThat(ReplayPlayer.nextStep(0, speed, true, 100_000) * 2).as("%s", speed)
                        .isEqualTo(speed.stepsPerFrame() * 5);
            }
        }
        assertThat(ReplayPlayer.nextStep(0, ReplaySpeed.FASTEST, true, 1234)).isEqualTo(1233);
    }

    @Test
    void theFastestShowsTheNewestSimulatedStep() {
        assertThat(ReplayPlayer.nextStep(0, ReplaySpeed.FASTEST, false, 1234)).isEqualTo(1233);
        assertThat(ReplayPlayer.nextStep(Integer.MAX_VALUE - 1, ReplaySpeed.FASTEST, false, 5)).isEqualTo(4);
    }

    @Test
    void fasterAndSlowerStopAtTheEnds() {
        assertThat(ReplaySpeed.FASTEST.faster()).isEqualTo(ReplaySpeed.FASTEST);
        assertThat(ReplaySpeed.QUARTER.slower()).isEqualTo(ReplaySpeed.QUARTER);
        assertThat(ReplaySpeed.NORMAL.faster()).isEqualTo(ReplaySpeed.DOUBLE);
    }
}
