package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** An arm's finished runs as the report reads them: bests in seed order, the failed share, the gaits. */
class ArmResultTest {
    private static final ArmResult ARM = new ArmResult(ResultsFixtures.BASE, List.of(
            ResultsFixtures.run(1, "crawling", 0, 5, 40),
            ResultsFixtures.run(2, "rolling", 3, 7, 20),
            ResultsFixtures.run(3, "crawling", 0, 1, 60)), 5);

    @Test
    void theBestsAreInSeedOrder() {
        assertThat(ARM.finalBests()).containsExactly(40, 20, 60);
        assertThat(ARM.bests(0)).containsExactly(5, 7, 1);
        assertThat(ARM.expected()).isEqualTo(5);
    }

    @Test
    void theFailedShareCountsRunsWithAnyFailureAndIsNotANumberWithoutRuns() {
        assertThat(ARM.failedShare()).isEqualTo(1.0 / 3);
        assertThat(new ArmResult(ResultsFixtures.BASE, List.of(), 4).failedShare()).isNaN();
    }

    @Test
    void theGaitsAreCountedByName() {
        assertThat(ARM.gaitCount("crawling")).isEqualTo(2);
        assertThat(ARM.gaitCount("rolling")).isEqualTo(1);
        assertThat(ARM.gaitCount("walking")).isZero();
    }
}
