package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** Where a creature's parts are at one instant: arrays of one length, copied in and out. */
class PoseTest {
    @Test
    void itKeepsItsOwnCopies() {
        double[] x = {1, 2};
        boolean[] touching = {true, false};
        Pose pose = new Pose(x, new double[] {3, 4}, new double[] {0.1, 0.2}, touching);
        x[0] = 99;
        touching[1] = true;
        pose.xPx()[1] = 99;
        pose.touching()[0] = false;

        assertThat(pose.xPx()).containsExactly(1, 2);
        assertThat(pose.touches(0)).isTrue();
        assertThat(pose.touches(1)).isFalse();
        assertThat(pose.parts()).isEqualTo(2);
    }

    @Test
    void withoutContactsNoPartTouches() {
        Pose pose = new Pose(new double[3], new double[3], new double[3]);

        assertThat(pose.touching()).containsExactly(false, false, false);
    }

    @Test
    void arraysOfDifferentLengthsAreRefused() {
        assertThatThrownBy(() -> new Pose(new double[2], new double[3], new double[2]))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("pose arrays differ in length");
        assertThatThrownBy(() -> new Pose(new double[2], new double[2], new double[2], new boolean[1]))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
