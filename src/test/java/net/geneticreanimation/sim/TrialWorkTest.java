package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.evolution.Genome;
import org.junit.jupiter.api.Test;

/** Every joint kind's drive reports the work it did, and measuring it changes no fitness. */
class TrialWorkTest {
    @Test
    void everyJointKindsDrivesDoWorkThatTheTrialReports() {
        for (JointKind kind : JointKind.values()) {
            PhysicsSettings physics = SimulationFixtures.PHYSICS.withJoint(kind);
            Blueprint blueprint = Blueprint.ORIGINAL.forJoint(kind);
            Genome genome = Genome.random(blueprint.genomeLength(), new SplittableRandom(7));
            Trial trial = new Trial(genome, physics, blueprint);
            assertThat(trial.workPx()).as(kind.key()).isZero();
            trial.advance(300);
            double early = trial.workPx();
            trial.advance(300);
            assertThat(early).as(kind.key()).isPositive();
            assertThat(trial.workPx()).as(kind.key()).isGreaterThan(early);
        }
    }

    @Test
    void theDistanceTaskScoresWhatTheFrontSegmentMoved() {
        Genome genome = Genome.random(Blueprint.ORIGINAL.genomeLength(), new SplittableRandom(3));
        Trial trial = new Trial(genome, SimulationFixtures.PHYSICS, Blueprint.ORIGINAL);
        double start = trial.body().xPx(trial.body().tracked());
        trial.advance(500);
        assertThat(trial.score().fitness()).isEqualTo(trial.body().xPx(trial.body().tracked()) - start);
    }
}
