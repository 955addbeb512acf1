package net.geneticreanimation.sim;

import static net.geneticreanimation.sim.SimulationFixtures.PHYSICS;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import java.util.List;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Test;

class TrialTest {
    private static final Genome ZERO_BRAIN = new Genome(new double[Blueprint.ORIGINAL.genomeLength()]);

    @Test
    void theWormStartsAsTheOriginalsStraightRowAboveTheGround() {
        Pose pose = new Trial(ZERO_BRAIN, PHYSICS, Blueprint.ORIGINAL).pose();
        for (int i = 0; i < BodyDefinition.WORM.partCount(); i++) {
            assertThat(pose.x(i)).isCloseTo(30 * i - 360, within(1e-3));
            assertThat(pose.y(i)).isCloseTo(170, within(1e-3));
            assertThat(pose.angle(i)).isZero();
        }
    }

    @Test
    void theWormFallsUnderTheOriginalsWeakGravityOfTenPixelsPerSecondSquared() {
        // Before it touches the ground (15 px below, about 1.7 s away) only gravity acts on the
        // worm as a whole: its centre of mass falls as the fixed-step integrator predicts,
        // g dt^2 n (n + 1) / 2 = 5.083 px after n = 60 steps of 1/60 s, and does not move sideways.
        Trial trial = new Trial(ZERO_BRAIN, PHYSICS, Blueprint.ORIGINAL);
        trial.advance(60);
        Pose pose = trial.pose();
        double meanX = 0;
        double meanY = 0;
        for (int i = 0; i < BodyDefinition.WORM.partCount(); i++) {
            meanX += pose.x(i) / BodyDefinition.WORM.partCount();
            meanY += pose.y(i) / BodyDefinition.WORM.partCount();
        }
        assertThat(meanY).isCloseTo(170 + 10.0 / 3600 * 60 * 61 / 2, within(1e-3));
        assertThat(meanX).isCloseTo(-300, within(1e-3));
    }

    @Test
    void fitnessIsTheFrontSegmentsDisplacementInOriginalPixels() {
        Trial trial = new Trial(SimulationFixtures.randomGenomes(1, 3).get(0), PHYSICS, Blueprint.ORIGINAL);
        assertThat(trial.score()).isEqualTo(Score.of(0));
        trial.advance(500);
        assertThat(trial.score().fitness()).isCloseTo(trial.pose().x(BodyDefinition.WORM.tracked()) - (-240), within(1e-3));
    }

    @Test
    void theSameGenomeGivesTheSameBitsEveryTime() {
        for (Genome genome : SimulationFixtures.randomGenomes(4, 17)) {
            Score first = Trial.evaluate(genome, PHYSICS, Blueprint.ORIGINAL, 1500);
            assertThat(Trial.evaluate(genome, PHYSICS, Blueprint.ORIGINAL, 1500)).isEqualTo(first);
        }
    }

    @Test
    void evaluationDoesNotDependOnWhatRanBefore() {
        List<Genome> genomes = SimulationFixtures.randomGenomes(3, 23);
        Score alone = Trial.evaluate(genomes.get(2), PHYSICS, Blueprint.ORIGINAL, 1000);
        Trial.evaluate(genomes.get(0), PHYSICS, Blueprint.ORIGINAL, 1000);
        Trial.evaluate(genomes.get(1), PHYSICS, Blueprint.ORIGINAL, 1000);
        assertThat(Trial.evaluate(genomes.get(2), PHYSICS, Blueprint.ORIGINAL, 1000)).isEqualTo(alone);
    }

    @Test
    void aBodyBeyondTheSaneBoundIsDetectedAndScoredAsFailed() {
        Arena arena = new Arena(PHYSICS);
        Trial trial = new Trial(ZERO_BRAIN, arena, Blueprint.ORIGINAL);
        trial.advance(10);
        for (Body segment : wormSegments(arena)) { // the whole worm, 250 000 px to the right
            segment.setTransform(segment.getPosition().add(new Vec2(5_000f, 0f)), segment.getAngle());
        }
        assertThat(trial.advance(100)).isEqualTo(1);
        assertThat(trial.failed()).isTrue();
        assertThat(trial.score()).isEqualTo(Score.failure());
        assertThat(trial.steps()).isEqualTo(11);
    }

    @Test
    void aNaNBodyIsDetectedAtOnceInsteadOfHangingTheSolver() {
        Arena arena = new Arena(PHYSICS);
        Trial trial = new Trial(ZERO_BRAIN, arena, Blueprint.ORIGINAL);
        wormSegments(arena).get(0).setLinearVelocity(new Vec2(Float.NaN, 0f));
        Assertions.assertTimeoutPreemptively(Duration.ofSeconds(20), () -> trial.advance(4000));
        assertThat(trial.failed()).isTrue();
        assertThat(trial.score().fitness()).isEqualTo(Score.FAILED_FITNESS);
    }

    @Test
    void aLifeSpanOfOneStepWorks() {
        assertThat(Trial.evaluate(ZERO_BRAIN, PHYSICS, Blueprint.ORIGINAL, 1).failed()).isFalse();
    }

    @Test
    void rejectsAGenomeThatDoesNotFitTheWorm() {
        assertThatThrownBy(() -> new Trial(new Genome(new double[16]), PHYSICS, Blueprint.ORIGINAL))
                .hasMessageContaining("needs 25 genes");
    }

    private static List<Body> wormSegments(Arena arena) {
        List<Body> segments = new java.util.ArrayList<>();
        for (Body body = arena.world().getBodyList(); body != null; body = body.getNext()) {
            if (body.getType() == BodyType.DYNAMIC) {
                segments.add(body);
            }
        }
        assertThat(segments).hasSize(BodyDefinition.WORM.partCount());
        return segments;
    }
}
