package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** A drive's declared parameter: a range that holds its default, and the test of a value against it. */
class DriveParameterTest {
    @Test
    void allowsIsTheClosedRange() {
        DriveParameter gain = new DriveParameter("gain", 0.5, 2, "1", "PER_S", "a gain", false, true);

        assertThat(gain.defaultValue()).isEqualTo(1);
        assertThat(gain.allows(0.5)).isTrue();
        assertThat(gain.allows(2)).isTrue();
        assertThat(gain.allows(0.49)).isFalse();
        assertThat(gain.allows(Double.NaN)).isFalse();
    }

    @Test
    void aDeclarationWhoseRangeIsEmptyOrDoesNotHoldItsDefaultIsRefused() {
        assertThatThrownBy(() -> new DriveParameter("gain", 2, 1, "1.5", "X", "h", false, true))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("gain: the range must be finite and not empty, was [2.0, 1.0]");
        assertThatThrownBy(() -> new DriveParameter("gain", 0, Double.POSITIVE_INFINITY, "1", "X", "h", false, true))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new DriveParameter("gain", 0, 1, "3", "X", "h", false, true))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("gain: the default 3 is out of its range");
    }

    @Test
    void theShippedDrivesDefaultsAreInsideTheirRanges() {
        for (DriveParameter parameter : JointKind.allParameters()) {
            assertThat(parameter.allows(parameter.defaultValue())).as(parameter.key()).isTrue();
            assertThat(parameter.key()).as("named after its drive").matches("[a-z]+-[a-z-]+");
        }
    }
}
