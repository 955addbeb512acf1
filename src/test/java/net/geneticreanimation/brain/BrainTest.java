package net.geneticreanimation.brain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class BrainTest {
    /** A two-node net: w[0][0]=0.5, w[0][1]=-1, w[1][0]=0.25, w[1][1]=1; one sensor feeding node 0. */
    private static final double[] TWO_NODES = {0.5, -1, 0.25, 1};

    @Test
    void squashIsTheOriginalFormulaAndEqualsTanh() {
        for (double x = -5; x <= 5; x += 0.125) {
            assertThat(Squash.apply(x)).isCloseTo(Math.tanh(x), within(1e-15));
        }
        assertThat(Squash.apply(0.5)).isEqualTo(2.0 / (1.0 + StrictMath.exp(-1.0)) - 1.0);
    }

    @Test
    void squashSaturatesWithoutNaN() {
        assertThat(Squash.apply(1e6)).isEqualTo(1.0);
        assertThat(Squash.apply(-1e6)).isEqualTo(-1.0);
        assertThat(Squash.apply(Double.MAX_VALUE)).isEqualTo(1.0);
    }

    @Test
    void nodesStartAtZero() {
        assertThat(new Brain(TWO_NODES).state()).containsExactly(0.0, 0.0);
    }

    @Test
    void oneThinkRunsTwoSynchronousUpdatesAsHandComputed() {
        // Hand computation: in0 = s(10). Update 1 from zero state: node0 = s(in0), node1 = s(0) = 0.
        // Update 2: node0 = s(in0 + 0.5 node0 - 1 node1), node1 = s(0.25 node0 + 1 node1).
        Brain brain = new Brain(TWO_NODES);
        brain.think(new double[] {10});
        assertThat(brain.node(0)).isCloseTo(0.88112962722887, within(1e-14));
        assertThat(brain.node(1)).isCloseTo(0.18813066769582343, within(1e-14));
    }

    @Test
    void stateCarriesOverBetweenSteps() {
        Brain brain = new Brain(TWO_NODES);
        brain.think(new double[] {10});
        brain.think(new double[] {-3});
        assertThat(brain.node(0)).isCloseTo(-0.9351011005638268, within(1e-14));
        assertThat(brain.node(1)).isCloseTo(0.22549968909737483, within(1e-14));
    }

    @Test
    void updateIsSynchronousNotSequential() {
        // Node 1 reads node 0 only. After the first update node 1 must still see node 0's old value (0):
        // a sequential update would give node1 = s(s(s(1))) after one step instead.
        double[] weights = {0, 0, 1, 0};
        Brain brain = new Brain(weights);
        brain.think(new double[] {1});
        double node0AfterFirstUpdate = Squash.apply(Squash.apply(1));
        assertThat(brain.node(1)).isCloseTo(Squash.apply(node0AfterFirstUpdate), within(1e-15));
    }

    @Test
    void inputsAreSquashedOnceAndSaturateNearTenPixels() {
        double[] zero = new double[25];
        Brain brain = new Brain(zero);
        brain.think(new double[] {10, -10, 0, 0.5});
        // With zero weights every node is s(s(input)): a 10 px difference is already almost 1 before the node squashes it.
        assertThat(brain.node(0)).isCloseTo(Squash.apply(Squash.apply(10)), within(1e-15));
        assertThat(brain.node(1)).isCloseTo(-Squash.apply(Squash.apply(10)), within(1e-15));
        assertThat(brain.node(3)).isCloseTo(Squash.apply(Squash.apply(0.5)), within(1e-15));
        assertThat(brain.node(4)).isZero();
    }

    @Test
    void outputsArePiTimesTheFirstNodes() {
        Brain brain = new Brain(TWO_NODES);
        brain.think(new double[] {10});
        assertThat(brain.targetAngle(0)).isEqualTo(brain.node(0) * Math.PI);
        assertThatThrownBy(() -> brain.targetAngle(1)).isInstanceOf(IndexOutOfBoundsException.class);
    }

    @Test
    void rejectsNonSquareOrNonFiniteWeights() {
        assertThatThrownBy(() -> new Brain(new double[24])).hasMessageContaining("not a square");
        assertThatThrownBy(() -> new Brain(new double[] {0, Double.NaN, 0, 0})).hasMessageContaining("not finite");
        assertThatThrownBy(() -> new Brain(TWO_NODES).think(new double[] {1, 2})).hasMessageContaining("sensors");
    }

    @Test
    void weightsAreCopiedIn() {
        double[] weights = TWO_NODES.clone();
        Brain brain = new Brain(weights);
        weights[0] = -1;
        brain.think(new double[] {10});
        assertThat(brain.node(0)).isCloseTo(0.88112962722887, within(1e-14));
    }
}
