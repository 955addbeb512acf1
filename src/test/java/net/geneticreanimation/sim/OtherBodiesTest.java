package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.SensorKind;
import net.geneticreanimation.creature.Sensors;
import net.geneticreanimation.evolution.Genome;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The shortest and the longest body, fed every input, live whole lives with either joint
 * without a broken simulation, and the same genome gives the same bits twice. (Whole
 * evolutions of 2, 3, 7 and 12 segments are measured in docs/results.md.)
 */
class OtherBodiesTest {
    private static final int LIFESPAN = 4000;

    @ParameterizedTest
    @CsvSource({"2, SERVO", "2, ORIGINAL", "12, SERVO", "12, ORIGINAL"})
    void randomBrainsLiveWholeLivesSoundly(int segments, JointKind joint) {
        Blueprint blueprint = Blueprint.builder().body(BodyDefinition.chain(segments))
                .sensors(new Sensors(SensorKind.ALL, 45)).freeNodes(2).joint(joint).build();
        PhysicsSettings physics = JointMechanismTest.physics(joint, SimulationFixtures.PHYSICS.gravity());
        SplittableRandom random = new SplittableRandom(segments);
        for (int g = 0; g < 3; g++) {
            Genome genome = Genome.random(blueprint.genomeLength(), random.split());
            Trial trial = new Trial(genome, physics, blueprint);

            assertThat(trial.advance(LIFESPAN)).as("steps of genome %d", g).isEqualTo(LIFESPAN);
            assertThat(trial.failed()).isFalse();
            assertThat(trial.pose().parts()).isEqualTo(segments);
            assertThat(Trial.evaluate(genome, physics, blueprint, LIFESPAN)).isEqualTo(trial.score());
        }
    }
}
