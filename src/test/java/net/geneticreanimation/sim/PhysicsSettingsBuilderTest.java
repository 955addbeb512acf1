package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.RunConfig;
import org.junit.jupiter.api.Test;

/**
 * The physics' builder starts from the built-in defaults, so that a component not given is the
 * default and not zero (a forgotten friction used to be 0 and pass).
 */
class PhysicsSettingsBuilderTest {
    @Test
    void oneSettingGivenTheRestAreTheBuiltInDefaults() {
        PhysicsSettings heavy = PhysicsSettings.builder().gravity(40).build();

        assertThat(heavy.gravity()).isEqualTo(40);
        assertThat(heavy.friction()).isEqualTo(0.2);
        assertThat(heavy.restitution()).isZero();
        assertThat(heavy.joint()).isEqualTo(JointKind.ORIGINAL);
        assertThat(heavy.model()).isEqualTo(ModelVersion.NEWEST);
        assertThat(heavy).isEqualTo(RunConfig.defaults().physics().withGravity(40));
        assertThat(PhysicsSettings.builder().build()).isEqualTo(RunConfig.defaults().physics());
    }
}
