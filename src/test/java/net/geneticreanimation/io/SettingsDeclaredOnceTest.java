package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.creature.Surface;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.testing.TestBodies;
import org.junit.jupiter.api.Test;

/**
 * Each setting is declared once, by its owner: the settings' parse type is made from the
 * declared range, the owner's record checks through the same declaration, and the rules between
 * settings run however a {@link RunConfig} is made.
 */
class SettingsDeclaredOnceTest {
    @Test
    void everyNumbersRangeInTheSettingsIsTheDeclaredOne() {
        for (Setting<?> setting : Setting.values()) {
            Parameter declared = setting.declaration();
            assertThat(declared.key()).isEqualTo(setting.key());
            if (declared.range() != null) {
                assertThat(setting.type().range()).as(setting.key()).isEqualTo(declared.range().text());
            }
        }
        assertThat(Setting.RESTITUTION.declaration()).isSameAs(Surface.RESTITUTION);
        assertThat(Setting.JOINT_STRENGTH.declaration()).isSameAs(PhysicsSettings.JOINT_STRENGTH);
        assertThat(Setting.POPULATION.declaration()).isSameAs(GaSettings.POPULATION);
    }

    @Test
    void aRestitutionOutOfRangeIsRefusedInOneWordingByTheFileTheRecordAndTheSurface() {
        String problem = "restitution must be in [0.0, 1.0], was 1.5";

        assertThatThrownBy(() -> RunConfig.from(SettingsFile.defaults().with(Setting.RESTITUTION, "1.5", "x.properties:3")))
                .isInstanceOf(InvalidSettingException.class).hasMessage("x.properties:3: " + problem);
        assertThatThrownBy(() -> PhysicsSettings.builder().restitution(1.5).build()).hasMessage(problem);
        assertThatThrownBy(() -> new Surface(0.2f, 1.5f, 0.01f)).hasMessage(problem);
    }

    @Test
    void theRulesBetweenSettingsRunForTheConstructorAsForTheFiles() throws InputFileException {
        RunConfig defaults = RunConfig.defaults();
        String file = TestBodies.path("test-quadruped").toString();
        var quadruped = defaults.blueprint().withBody(BodyFile.read(TestBodies.path("test-quadruped")));
        PhysicsSettings strong = defaults.physics().withJointStrength(10, false);

        String fromFiles = null;
        try {
            RunConfig.from(SettingsFile.defaults().with(Setting.BODY, file, "--body")
                    .with(Setting.JOINT_STRENGTH, "10", "--joint-strength"));
        } catch (InvalidSettingException e) {
            fromFiles = e.getMessage();
        }
        assertThat(fromFiles).startsWith("--joint-strength: joint-strength must be at most");
        String reason = fromFiles.substring("--joint-strength: ".length());
        assertThatThrownBy(() -> new RunConfig(2, 1, 10, defaults.ga(), strong, quadruped))
                .isInstanceOf(IllegalArgumentException.class).hasMessage(reason);
        assertThat(new RunConfig(2, 1, 10, defaults.ga(), defaults.physics(), quadruped).blueprint().body().name())
                .isEqualTo("test-quadruped");
    }

    @Test
    void theEliteRuleIsTheGaSettingsOwnInBothWordings() {
        assertThatThrownBy(() -> RunConfig.from(SettingsFile.defaults().with(Setting.ELITE, "12", "--elite")))
                .isInstanceOf(InvalidSettingException.class).hasMessage("--elite: elite must be in 0..10, was 12");
        assertThatThrownBy(() -> GaSettings.builder().eliteCount(12).build())
                .isInstanceOf(IllegalArgumentException.class).hasMessage("elite must be in 0..10, was 12");
    }
}
