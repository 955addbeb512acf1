package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** When the running evolution keeps its worms' lives: a pure decision. */
class LifeKeepingTest {
    /** 10 evaluations at 5 a second: a generation takes 2 s, so lives are kept within 6 s of the replay's end. */
    private static final double SECONDS_PER_GENERATION = 10 / 5.0;
    private static final double NO_RATE_YET = Double.POSITIVE_INFINITY;
    private static final double PAUSED = Double.POSITIVE_INFINITY;
    private static final boolean FOLLOWING_THE_WHOLE_GENERATION = true;

    @Test
    void livesAreKeptWhenTheReplayEndsWithinThreeGenerationsTime() {
        assertThat(LifeKeeping.worthKeeping(FOLLOWING_THE_WHOLE_GENERATION, 6, SECONDS_PER_GENERATION)).isTrue();
        assertThat(LifeKeeping.worthKeeping(FOLLOWING_THE_WHOLE_GENERATION, 6.01, SECONDS_PER_GENERATION)).isFalse();
    }

    @Test
    void beforeAnyRateIsKnownLivesAreKept() {
        assertThat(LifeKeeping.worthKeeping(FOLLOWING_THE_WHOLE_GENERATION, 1000, NO_RATE_YET)).isTrue();
        assertThat(LifeKeeping.worthKeeping(FOLLOWING_THE_WHOLE_GENERATION, PAUSED, NO_RATE_YET)).isTrue();
    }

    @Test
    void withoutTheWholeGenerationOrFollowingNothingIsKept() {
        assertThat(LifeKeeping.worthKeeping(!FOLLOWING_THE_WHOLE_GENERATION, 0, SECONDS_PER_GENERATION)).isFalse();
    }

    @Test
    void aPausedReplayNeverEndsSoNothingIsKept() {
        assertThat(LifeKeeping.worthKeeping(FOLLOWING_THE_WHOLE_GENERATION, PAUSED, SECONDS_PER_GENERATION)).isFalse();
    }
}
