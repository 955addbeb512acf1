package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;

/** The figures of a set of worms, on made-up motions: percentiles and shares over the sound ones, the gaits counted. */
class MotionSummaryTest {
    private static Motion motion(double fitness, String gait, double turns, double jumpPx) {
        return new Motion(fitness, false, gait, turns, 0.1, jumpPx, 0.05, jumpPx, 0.5, 0.2, Optional.empty());
    }

    private static final Motion FAILED = new Motion(-1, true, Motion.FAILED, 0, 0, 0, 0, 0, 9, 1, Optional.empty());

    @Test
    void percentilesInterpolateBetweenRanksAndAreNotANumberForNone() {
        double[] sorted = {0, 10, 20, 30, 40};
        assertThat(MotionSummary.percentile(sorted, 50)).isEqualTo(20);
        assertThat(MotionSummary.percentile(sorted, 10)).isCloseTo(4, within(1e-12));
        assertThat(MotionSummary.percentile(sorted, 100)).isEqualTo(40);
        assertThat(MotionSummary.percentile(new double[] {7}, 90)).isEqualTo(7);
        assertThat(MotionSummary.percentile(new double[0], 50)).isNaN();
    }

    @Test
    void sharesAndPercentilesLeaveTheFailedWormsOut() {
        MotionSummary summary = MotionSummary.of(List.of(motion(10, "crawling", 0, 0), motion(30, "crawling", 0, 25),
                motion(60, "rolling", 1.5, 5), motion(100, "peristaltic", -2, 40), FAILED));

        assertThat(summary.worms()).isEqualTo(5);
        assertThat(summary.failed()).isEqualTo(1);
        assertThat(summary.fitnessMedian()).isEqualTo(45);
        assertThat(summary.fitnessP10()).isCloseTo(16, within(1e-9));
        assertThat(summary.movingShare()).as("over 20 px").isEqualTo(0.75);
        assertThat(summary.farShare()).as("over 50 px").isEqualTo(0.5);
        assertThat(summary.jumpingShare()).as("a jump of 20 px").isEqualTo(0.5);
        assertThat(summary.rollingShare()).as("a turn either way").isEqualTo(0.5);
        assertThat(summary.settledJumpMedian()).isEqualTo(15);
        assertThat(summary.largestBend()).as("the failed worm's 9 left out").isEqualTo(0.5);
        assertThat(summary.foldedShare()).isCloseTo(0.2, within(1e-12));
    }

    @Test
    void everyGaitIsCountedInOrderTheLeggedOnesOnlyWhenABodyHasFeet() {
        MotionSummary summary = MotionSummary.of(List.of(motion(10, "crawling", 0, 0), motion(30, "crawling", 0, 0),
                motion(60, "rolling", 1.5, 0), FAILED));

        assertThat(summary.gait("crawling")).isEqualTo(2);
        assertThat(summary.gait("walking")).isZero();
        assertThat(summary.gaitNames()).startsWith("rolling / hop-rolling / ").endsWith(" / failed")
                .doesNotContain("walking").contains("crawling");
        List<String> names = List.of(summary.gaitNames().split(" / "));
        List<String> counts = List.of(summary.gaitCounts().split(" / "));
        assertThat(counts).hasSameSizeAs(names);
        assertThat(counts.get(names.indexOf("crawling"))).isEqualTo("2");
        assertThat(counts.get(names.indexOf("failed"))).isEqualTo("1");
    }

    @Test
    void aSetOfOnlyFailedWormsHasNoShares() {
        MotionSummary summary = MotionSummary.of(List.of(FAILED));

        assertThat(summary.movingShare()).isNaN();
        assertThat(summary.fitnessMedian()).isNaN();
        assertThat(summary.largestBend()).isNaN();
    }
}
