package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** When the running evolution keeps its worms' lives: a pure decision. */
class LifeKeepingTest {
    /** 10 evaluations at 5 a second: a generation takes 2 s, so lives are kept within 6 s of the replay's end. */
    private static final int EVALUATIONS = 10;
    private static final double RATE = 5;

    @Test
    void livesAreKeptWhenTheReplayEndsWithinThreeGenerationsTime() {
        assertThat(LifeKeeping.worthKeeping(true, true, 6, EVALUATIONS, RATE)).isTrue();
        assertThat(LifeKeeping.worthKeeping(true, true, 6.01, EVALUATIONS, RATE)).isFalse();
    }

    @Test
    void beforeAnyRateIsKnownLivesAreKept() {
        assertThat(LifeKeeping.worthKeeping(true, true, 1000, EVALUATIONS, 0)).isTrue();
    }

    @Test
    void withoutTheWholeGenerationOrFollowingNothingIsKept() {
        assertThat(LifeKeeping.worthKeeping(false, true, 0, EVALUATIONS, RATE)).isFalse();
        assertThat(LifeKeeping.worthKeeping(true, false, 0, EVALUATIONS, RATE)).isFalse();
    }

    @Test
    void aPausedReplayNeverEndsSoNothingIsKept() {
        assertThat(LifeKeeping.worthKeeping(true, true, Double.POSITIVE_INFINITY, EVALUATIONS, RATE)).isFalse();
    }
}
