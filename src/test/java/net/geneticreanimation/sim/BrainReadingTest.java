package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** The brain at one step: one input per node, and copies in and out. */
class BrainReadingTest {
    @Test
    void itHoldsEachNodesValueAndInputAsCopies() {
        double[] nodes = {0.5, -0.25};
        BrainReading reading = new BrainReading(nodes, new double[] {1, 0});
        nodes[0] = 9;
        reading.nodes()[1] = 9;

        assertThat(reading.size()).isEqualTo(2);
        assertThat(reading.node(0)).isEqualTo(0.5);
        assertThat(reading.node(1)).isEqualTo(-0.25);
        assertThat(reading.input(0)).isEqualTo(1);
        assertThat(BrainReading.NONE.size()).isZero();
    }

    @Test
    void aReadingWithoutOneInputPerNodeIsRefused() {
        assertThatThrownBy(() -> new BrainReading(new double[3], new double[2]))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("a reading has one input per node: 3 nodes, 2 inputs");
    }
}
