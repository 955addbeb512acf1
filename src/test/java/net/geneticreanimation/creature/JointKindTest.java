package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The joint kinds: each builds its own drive from the settings, scaled by the strength, and says what it is. */
class JointKindTest {
    private static final double STEP = 1 / 60.0;

    @Test
    void eachKindBuildsItsOwnDriveWithItsStrengthScaled() {
        DriveSettings settings = DriveSettings.defaults();

        assertThat(JointKind.ORIGINAL.drive(settings, 2, STEP))
                .isEqualTo(new RodSpring(2 * JointDrive.ORIGINAL_SPRING_CONSTANT, STEP));
        assertThat(JointKind.REVOLUTE_SPRING.drive(settings, 0.5, STEP))
                .isEqualTo(new RevoluteSpring(0.5 * JointDrive.ORIGINAL_SPRING_CONSTANT));
        assertThat(JointKind.SERVO.drive(settings, 3, STEP))
                .isEqualTo(new Servo(Servo.GAIN.defaultValue(), 3 * Servo.MAX_TORQUE.defaultValue()));
        assertThat(JointKind.MUSCLE.drive(settings.with(Muscle.STRENGTH, 10), 2, STEP)).isEqualTo(new Muscle(20));
    }

    @Test
    void theOutputsPerGapOfAKindAreTheOnesItsDriveTakes() {
        for (JointKind kind : JointKind.values()) {
            assertThat(kind.drive(DriveSettings.defaults(), 1, STEP).outputsPerGap()).as(kind.key())
                    .isEqualTo(kind.outputsPerGap());
        }
        assertThat(JointKind.MUSCLE.outputsPerGap()).isEqualTo(2);
        assertThat(JointKind.MUSCLE.changesLength()).isTrue();
        assertThat(JointKind.SERVO.changesLength()).isFalse();
    }

    @Test
    void theRevoluteJointsAndOnlyThemCanHaveLimits() {
        assertThat(JointKind.withLimits()).containsExactly(JointKind.SERVO, JointKind.REVOLUTE_SPRING);
        assertThat(JointKind.ORIGINAL.hasLimits()).isFalse();
        assertThat(JointKind.MUSCLE.hasLimits()).isFalse();
    }

    @Test
    void everyParameterIsSomeKindsAndAllParametersListsEachOnceKindAfterKind() {
        List<DriveParameter> expected = new ArrayList<>();
        for (JointKind kind : JointKind.values()) {
            expected.addAll(kind.parameters());
        }
        assertThat(JointKind.allParameters()).isEqualTo(expected).doesNotHaveDuplicates()
                .contains(Servo.GAIN, Servo.MAX_TORQUE, Muscle.STRENGTH);
        assertThat(JointKind.ORIGINAL.parameters()).isEmpty();
    }

    @Test
    void theKeysAreTheSettingsNamesAndTheHelpNamesEveryKind() {
        assertThat(new JointKind.Keys()).containsExactly("original", "servo", "revolute-spring", "muscle");
        String described = JointKind.described();
        for (JointKind kind : JointKind.values()) {
            assertThat(described).contains(kind.key() + " (" + kind.description() + ")");
        }
        assertThat(described).contains(" or muscle (");
    }
}
