package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Every shipped body with a brain that outputs nothing, dropped as every life starts: model 2's
 * {@code jump} scores its drop, model 3's nothing but the wobble of its lowest point at rest
 * (docs/model.md, "Tasks").
 */
class JumpFromRestTest {
    private static final int LIFESPAN = 4000;

    @ParameterizedTest
    @ValueSource(strings = {"worm", "snake-12", "quadruped", "biped", "starfish"})
    void aStillBodyScoresItsDropUnderModelTwoAndUnderTwoPixelsFromModelThree(String body) throws Exception {
        RunConfig config = RunConfig.from(RunConfig.defaults().toSettingValues("test").with(Setting.BODY, body, "test")
                .with(Setting.TASK, "jump", "test"));
        Genome still = new Genome(new double[config.genomeLength()]);
        PhysicsSettings physics = config.physics();

        double v3 = Trial.evaluate(still, physics, config.blueprint(), LIFESPAN).fitness();
        double v2 = Trial.evaluate(still, physics.withModel(ModelVersion.V2), config.blueprint(), LIFESPAN).fitness();

        assertThat(physics.model()).isEqualTo(ModelVersion.V3);
        assertThat(v3).as("%s, model 3", body).isBetween(0.0, Task.JUMP_REST_PX);
        assertThat(v2).as("%s, model 2", body).isGreaterThan(9.0);
    }
}
