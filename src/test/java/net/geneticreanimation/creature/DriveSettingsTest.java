package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** The drive parameters' values: every one at its default to start, each changed alone and only within its range. */
class DriveSettingsTest {
    @Test
    void theDefaultsHoldEveryKindsParameterAtItsDeclaredDefault() {
        DriveSettings defaults = DriveSettings.defaults();

        for (DriveParameter parameter : JointKind.allParameters()) {
            assertThat(defaults.get(parameter)).as(parameter.key()).isEqualTo(parameter.defaultValue());
        }
    }

    @Test
    void withChangesOneParameterAndLeavesTheOthersAndTheOriginal() {
        DriveSettings defaults = DriveSettings.defaults();

        DriveSettings changed = defaults.with(Servo.GAIN, 12);

        assertThat(changed.get(Servo.GAIN)).isEqualTo(12);
        assertThat(changed.get(Servo.MAX_TORQUE)).isEqualTo(Servo.MAX_TORQUE.defaultValue());
        assertThat(changed.get(Muscle.STRENGTH)).isEqualTo(Muscle.STRENGTH.defaultValue());
        assertThat(defaults.get(Servo.GAIN)).isEqualTo(Servo.GAIN.defaultValue());
        assertThat(changed).isNotEqualTo(defaults).isEqualTo(defaults.with(Servo.GAIN, 12))
                .hasSameHashCodeAs(defaults.with(Servo.GAIN, 12));
    }

    @Test
    void aValueOutsideItsParametersRangeIsRefusedNamingTheRange() {
        assertThatThrownBy(() -> DriveSettings.defaults().with(Servo.GAIN, Servo.GAIN.max() * 2))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("servo-gain must be in [" + Servo.GAIN.min() + ", " + Servo.GAIN.max() + "], was "
                        + Servo.GAIN.max() * 2);
        assertThatThrownBy(() -> DriveSettings.defaults().with(Muscle.STRENGTH, 0))
                .isInstanceOf(IllegalArgumentException.class).hasMessageStartingWith("muscle-strength must be in");
        assertThatThrownBy(() -> DriveSettings.defaults().with(Muscle.STRENGTH, Double.NaN))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void aParameterNoDriveDeclaresIsRefused() {
        DriveParameter stray = new DriveParameter("stray", 0, 1, "0.5", "PER_S", "no drive's", false, false);

        assertThatThrownBy(() -> DriveSettings.defaults().get(stray)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("no joint drive declares stray");
        assertThatThrownBy(() -> DriveSettings.defaults().with(stray, 0.5)).isInstanceOf(IllegalArgumentException.class);
    }
}
