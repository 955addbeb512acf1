package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** The follow targets reached on each side, on a life moved by hand. */
class FollowSidesTest {
    @Test
    void aTargetIsReachedWhenHalfItsDistanceIsClosedBeforeItMovesAndTheLastCutShortIsLeftOut() {
        FollowSides sides = new FollowSides(10);
        sides.observe(0, 0, 200); // right, 200 px away
        for (int step = 1; step < 10; step++) {
            sides.observe(step, step == 5 ? 110 : 20, 200); // 110: closer than half the distance once
        }
        sides.observe(10, 20, 20 - 150); // moved: left, 150 px away
        for (int step = 11; step < 20; step++) {
            sides.observe(step, 20 - 70, 20 - 150); // 70 of 150 closed: not half
        }
        sides.observe(20, -50, 100); // moved: right, 150 px away
        for (int step = 21; step < 30; step++) {
            sides.observe(step, 30, 100); // 80 of 150 closed: reached
        }
        sides.observe(30, 30, -300); // moved: left
        for (int step = 31; step < 35; step++) {
            sides.observe(step, -300, -300); // reached, but the life ends before it moves: left out
        }
        assertThat(sides.rightTargets()).isEqualTo(2);
        assertThat(sides.rightReached()).isEqualTo(2);
        assertThat(sides.leftTargets()).isEqualTo(1);
        assertThat(sides.leftReached()).isZero();
        assertThat(sides.rightShare()).isEqualTo(1.0);
        assertThat(sides.leftShare()).isZero();
        assertThat(sides).hasToString("left 0 of 1 (0.00), right 2 of 2 (1.00)");
    }

    @Test
    void theStepOfTheMoveStillCountsTowardsTheOldTarget() {
        FollowSides sides = new FollowSides(3);
        sides.observe(0, 0, -100);
        sides.observe(1, 0, -100);
        sides.observe(2, 0, -100);
        sides.observe(3, -60, 200); // at -60 on the step it moved: 60 of 100 closed
        assertThat(sides.leftReached()).isEqualTo(1);
        assertThat(new FollowSides(5).leftShare()).isNaN();
        assertThatThrownBy(() -> new FollowSides(0)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void aLifeOfTheFollowTaskCountsEveryWholePeriodOnceOnItsSide() {
        PhysicsSettings physics = SimulationFixtures.PHYSICS.toBuilder().task(Task.FOLLOW).followPeriod(50).build();
        Trial trial = new Trial(new net.geneticreanimation.evolution.Genome(new double[
                net.geneticreanimation.creature.Blueprint.ORIGINAL.genomeLength()]), physics,
                net.geneticreanimation.creature.Blueprint.ORIGINAL);
        FollowSides sides = new FollowSides(physics.followPeriod());
        int tracked = trial.body().tracked();
        sides.observe(0, trial.body().xPx(tracked), trial.targetXPx());
        while (trial.steps() < 420) {
            trial.advance(1);
            sides.observe(trial.steps(), trial.body().xPx(tracked), trial.targetXPx());
        }
        // 420 steps: 8 whole periods of 50, the ninth cut short.
        assertThat(sides.leftTargets() + sides.rightTargets()).isEqualTo(8);
        assertThat(sides.leftTargets()).isPositive();
        assertThat(sides.rightTargets()).isPositive();
    }
}
