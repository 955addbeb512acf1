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
        /** How far each part reaches below its centre, px: 0 (points) unless a test gives them a size. */
        double depth;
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
        public double depthBelowCentrePx(int i) {
            return depth;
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
    void modelTwosJumpScoresABodyLiftedByAKnownHeightAfterItsFixedSettling() {
        PosedBody body = new PosedBody();
        Task.Tally tally = Task.JUMP.start(body, PHYSICS.withModel(ModelVersion.V2));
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

    /** Model 2 counts from step 61, before a drop of 104 steps has ended: the flaw model 3 mends. */
    @Test
    void aStillBodyDroppedOntoTheGroundScoresNothingFromModelThreeButItsDropUnderModelTwo() {
        PhysicsSettings v2 = PHYSICS.withModel(ModelVersion.V2);
        assertThat(PHYSICS.model()).isEqualTo(ModelVersion.NEWEST).isEqualTo(ModelVersion.V3);
        for (ModelVersion model : new ModelVersion[] {ModelVersion.V2, ModelVersion.V3}) {
            PosedBody body = dropped();
            Task.Tally tally = Task.JUMP.start(body, PHYSICS.withModel(model));
            for (int step = 1; step <= 4000; step++) {
                body.move(0, step <= 104 ? 15.0 / 104 : 0); // 15 px down in 104 steps, then lying still
                tally.step(body);
            }
            assertThat(tally.fitness(body, 0)).as("model %s", model.key())
                    .isEqualTo(model == ModelVersion.V3 ? 0.0 : 5 + 15 - 61 * (15.0 / 104), within(1e-9));
        }
        assertThat(v2.model().jumpsFromRest()).isFalse();
    }

    /** A worm's 10 px thick segments held 15 px above the ground, as the worm starts. */
    private static PosedBody dropped() {
        PosedBody body = new PosedBody();
        body.depth = 5;
        body.move(0, -20);
        return body;
    }

    @Test
    void fromModelThreeABodyLiftedByAKnownHeightAfterRestingScoresThatHeightOfItsLowestPoint() {
        PosedBody body = dropped();
        Task.Tally tally = Task.JUMP.start(body, PHYSICS);
        tally.step(body); // in the air: left out
        body.move(0, 15);
        for (int i = 0; i < Task.JUMP_REST_STEPS - 1; i++) {
            tally.step(body);
        }
        body.move(0, -40); // one step short of rest: left out, and the count starts again
        tally.step(body);
        body.move(0, 40 - Task.JUMP_REST_PX); // resting within the 2 px
        for (int i = 0; i < Task.JUMP_REST_STEPS; i++) {
            tally.step(body);
        }
        assertThat(tally.fitness(body, 0)).isZero();
        body.move(5, -30);
        body.y[0] += 10; // the lowest part's lowest point is 20 + 2 px up
        tally.step(body);
        body.move(0, 30);
        tally.step(body);
        assertThat(tally.fitness(body, 0)).isEqualTo(22.0, within(1e-9));
    }

    @Test
    void fromModelThreeABodyThatNeverRestsScoresNothing() {
        PosedBody body = dropped();
        Task.Tally tally = Task.JUMP.start(body, PHYSICS);
        for (int i = 0; i < 4000; i++) {
            body.move(0, i % 20 < 10 ? 2 : -2); // bouncing, never Task.JUMP_REST_STEPS on the ground
            tally.step(body);
        }
        assertThat(tally.fitness(body, 0)).isZero();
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
