package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Optional;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import org.junit.jupiter.api.Test;

/** How one worm moved in its life: the same fitness as its trial, and a gait named for it. */
class MotionTest {
    @Test
    void aMotionScoresAsItsTrialDoesAndNamesAGait() {
        Genome genome = SimulationFixtures.randomGenomes(1, 21).get(0);
        int lifespan = 300;

        Motion motion = Motion.of(genome, SimulationFixtures.PHYSICS, Blueprint.ORIGINAL, lifespan);
        Trial trial = new Trial(genome, SimulationFixtures.PHYSICS, Blueprint.ORIGINAL);
        trial.advance(lifespan);

        assertThat(motion.fitness()).isEqualTo(trial.score().fitness());
        assertThat(motion.failed()).isFalse();
        assertThat(motion.gait()).isNotEqualTo(Motion.FAILED).isNotEmpty();
        assertThat(motion.legged()).as("a worm has no feet").isFalse();
        assertThat(motion.settledAirborneShare()).isBetween(0.0, 1.0);
        assertThat(motion.highestJumpPx()).isGreaterThanOrEqualTo(motion.settledHighestJumpPx());
        assertThat(motion.workPx()).isEqualTo(trial.workPx()).isPositive();
    }

    @Test
    void itRollsWhenItTurnedOverEitherWayAndNeverWhenItFailed() {
        assertThat(new Motion(1, false, "rolling", -Gait.ROLLING_TURNS, 0, 0, 0, 0, 0, 0, Optional.empty()).rolls()).isTrue();
        assertThat(new Motion(1, false, "crawling", 0.9 * Gait.ROLLING_TURNS, 0, 0, 0, 0, 0, 0, Optional.empty()).rolls())
                .isFalse();
        assertThat(new Motion(1, true, Motion.FAILED, 5, 0, 0, 0, 0, 0, 0, Optional.empty()).rolls()).isFalse();
        assertThat(new Motion(1, false, "crawling", 0, 0, 0, 0, 0, 0, 0, Optional.empty()).workPx()).as("not measured")
                .isNaN();
    }
}
