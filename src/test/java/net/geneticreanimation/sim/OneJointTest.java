package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import org.junit.jupiter.api.Test;

/**
 * The run's joint is one: the blueprint's (which gives the brain its outputs and the drawing its
 * joints) and the physics' (which builds the drives) must name the same kind, or no trial and no
 * run config is built. Before, an original blueprint under servo physics ran, each gap a servo
 * fed outputs meant for the rod and spring.
 */
class OneJointTest {
    private static final PhysicsSettings SERVO = SimulationFixtures.PHYSICS.withJoint(JointKind.SERVO);

    @Test
    void aBlueprintOfOneJointUnderPhysicsOfAnotherIsRefusedWhereTheTrialIsBuilt() {
        Genome genome = new Genome(new double[Blueprint.ORIGINAL.genomeLength()]);

        assertThatThrownBy(() -> new Trial(genome, SERVO, Blueprint.ORIGINAL))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("the blueprint's joint is original but the physics' joint is servo: they must be the same");
        assertThatThrownBy(() -> new Arena(SERVO).addAnimal(Blueprint.ORIGINAL.forJoint(JointKind.MUSCLE)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("muscle");
    }

    @Test
    void theSameJointOnBothSidesLivesItsLife() {
        Blueprint servo = Blueprint.ORIGINAL.forJoint(JointKind.SERVO);
        Trial trial = new Trial(new Genome(new double[servo.genomeLength()]), SERVO, servo);

        assertThat(trial.advance(60)).isEqualTo(60);
        assertThat(trial.failed()).isFalse();
    }

    @Test
    void aRunConfigOfTwoJointsIsRefusedHowEverItIsMade() {
        RunConfig defaults = RunConfig.defaults();

        assertThat(defaults.blueprint().joint()).isEqualTo(defaults.physics().joint());
        assertThatThrownBy(() -> new RunConfig(1, 1, 1, defaults.ga(), SERVO, defaults.blueprint()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("must be the same");
    }
}
