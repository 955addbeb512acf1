package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.SensedBody;
import net.geneticreanimation.creature.SensorKind;
import net.geneticreanimation.io.TerrainFile;
import org.junit.jupiter.api.Test;

/** Each task's fitness on a life posed by hand, so the definitions of docs/model.md are what is computed. */
class TaskTest {
    private static final PhysicsSettings PHYSICS = SimulationFixtures.PHYSICS;
    private static final double GROUND = PixelScale.GROUND_TOP_PX;

    /** Three parts in a row on flat ground, the last one tracked; moved by hand. */
    private static final class PosedBody implements SensedBody {
        final double[] x = {0, 30, 60};
        final double[] y = {GROUND, GROUND, GROUND};
        double target = Double.NaN;

        void move(double dx, double dy) {
            for (int i = 0; i < x.length; i++) {
                x[i] += dx;
                y[i] += dy;
            }
        }

        @Override
        public int parts() {
            return x.length;
        }

        @Override
        public double xPx(int i) {
            return x[i];
        }

        @Override
        public double yPx(int i) {
            return y[i];
        }

        @Override
        public double angle(int i) {
            return 0;
        }

        @Override
        public boolean touchesGround(int i) {
            return false;
        }

        @Override
        public double targetXPx() {
            return target;
        }
    }

    @Test
    void distanceIsTheTrackedPartsDisplacement() {
        PosedBody body = new PosedBody();
        Task.Tally tally = Task.DISTANCE.start(body, PHYSICS);
        body.move(37.5, -4);
        tally.step(body);
        assertThat(tally.fitness(body, 123)).isEqualTo(37.5);
    }

    @Test
    void aBodyLiftedByAKnownHeightAfterSettlingScoresThatHeight() {
        PosedBody body = new PosedBody();
        Task.Tally tally = Task.JUMP.start(body, PHYSICS);
        body.move(0, -80); // during the settling: left out
        for (int i = 0; i < Task.JUMP_SETTLING_STEPS; i++) {
            tally.step(body);
        }
        body.move(0, 80);
        tally.step(body);
        assertThat(tally.fitness(body, 0)).isZero();
        body.move(5, -42);
        body.y[0] += 10; // the lowest part is 32 px up
        tally.step(body);
        body.move(0, 32);
        tally.step(body);
        assertThat(tally.fitness(body, 0)).isEqualTo(32.0);
    }

    @Test
    void climbIsTheHeightTheTrackedPartGained() {
        PosedBody body = new PosedBody();
        Task.Tally tally = Task.CLIMB.start(body, PHYSICS);
        body.move(100, -25);
        body.y[2] -= 15;
        tally.step(body);
        assertThat(tally.fitness(body, 0)).isEqualTo(40.0);
    }

    @Test
    void climbIsRefusedOnFlatGroundAndRunsOnSteps() {
        assertThat(Task.CLIMB.problem(PHYSICS)).hasValueSatisfying(why -> assertThat(why).contains("flat"));
        assertThat(Task.CLIMB.problem(PHYSICS.toBuilder().terrain(TerrainFile.shipped("steps-up")).build())).isEmpty();
        assertThat(Task.DISTANCE.problem(PHYSICS)).isEmpty();
    }

    @Test
    void aBodyMovedTowardsTheTargetByAKnownDistanceScoresItOverTheTime() {
        PosedBody body = new PosedBody();
        PhysicsSettings physics = PHYSICS.toBuilder().task(Task.FOLLOW).followPeriod(1000).build();
        Task.Tally tally = Task.FOLLOW.start(body, physics);
        double target = tally.targetXPx();
        assertThat(target).isEqualTo(Task.followTargetXPx(0, 60));
        assertThat(Math.abs(target - 60)).isBetween(Task.FOLLOW_NEAR_PX, Task.FOLLOW_FAR_PX);
        double towards = Math.signum(target - 60);
        for (int i = 0; i < 60; i++) {
            body.move(towards * 0.5, 0);
            tally.step(body);
        }
        body.move(-towards * 10, 0); // and 10 px back
        tally.step(body);
        assertThat(tally.fitness(body, 0)).isCloseTo(20.0 / (61 * physics.timeStep()), within(1e-9));
    }

    @Test
    void theFollowTargetMovesEveryPeriodToSeededSidesOfBoth() {
        PosedBody body = new PosedBody();
        PhysicsSettings physics = PHYSICS.toBuilder().task(Task.FOLLOW).followPeriod(3).build();
        Task.Tally tally = Task.FOLLOW.start(body, physics);
        double[] sides = new double[8];
        for (int k = 0; k < sides.length; k++) {
            assertThat(tally.targetXPx()).isEqualTo(Task.followTargetXPx(k, 60));
            sides[k] = Math.signum(tally.targetXPx() - 60);
            for (int i = 0; i < 3; i++) {
                tally.step(body);
            }
        }
        assertThat(Arrays.stream(sides).distinct().count()).isEqualTo(2);
    }

    @Test
    void theTargetInputGivesBearingAndDistanceInTheTrackedPartsFrame() {
        PosedBody body = new PosedBody();
        body.target = 60 - 250;
        assertThat(SensorKind.TARGET.key()).isEqualTo("target");
        net.geneticreanimation.creature.Sensors sensors = new net.geneticreanimation.creature.Sensors(
                java.util.List.of(SensorKind.TARGET), 60);
        double[] inputs = new double[2];
        sensors.read(body, 1, inputs);
        assertThat(inputs[0]).isEqualTo(Math.PI);
        assertThat(inputs[1]).isEqualTo(2.5);
    }

    @Test
    void distancePerEnergyIsTheDistanceOverTheWorkInThousands() {
        PosedBody body = new PosedBody();
        Task.Tally tally = Task.DISTANCE_PER_ENERGY.start(body, PHYSICS);
        body.move(30, 0);
        tally.step(body);
        assertThat(tally.fitness(body, 3000)).isEqualTo(10.0);
        assertThat(tally.fitness(body, 0)).isZero();
    }

    @Test
    void everyTaskIsFoundByItsKey() {
        for (Task task : Task.ALL) {
            assertThat(Task.ofKey(task.key())).hasValue(task);
            assertThat(task.unit()).isNotBlank();
        }
        assertThat(Task.ofKey("fly")).isEmpty();
    }
}
