package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** The original's effector: a command follows its target by at most one step's worth. */
class EffectorTest {
    @Test
    void theCommandMovesAtMostItsStepTowardsTheTargetAndStopsOnIt() {
        Effector effector = new Effector(0.25);

        assertThat(effector.next(0, 1)).isEqualTo(0.25);
        assertThat(effector.next(0, -1)).isEqualTo(-0.25);
        assertThat(effector.next(0.9, 1)).isEqualTo(1);
        assertThat(effector.next(1, 1)).isEqualTo(1);
    }

    @Test
    void theOriginalsCrossesHalfATurnInTenSteps() {
        double command = 0;
        for (int step = 0; step < 10; step++) {
            command = Effector.ORIGINAL.next(command, Math.PI);
        }
        assertThat(command).isCloseTo(Math.PI, within(1e-12));
        assertThat(Effector.ORIGINAL.next(0, Math.PI)).isCloseTo(Math.PI / 10, within(1e-15));
    }

    @Test
    void aStepThatIsNotPositiveAndFiniteIsRefused() {
        assertThatThrownBy(() -> new Effector(0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("effector step must be positive and finite, was 0.0");
        assertThatThrownBy(() -> new Effector(Double.POSITIVE_INFINITY)).isInstanceOf(IllegalArgumentException.class);
    }
}
