package net.geneticreanimation.brain;

import java.util.Arrays;

/**
 * The original's Hopfield-style net: N fully connected nodes (self-arcs included), N - 1
 * sensor inputs, synchronous updates, outputs scaled by π.
 *
 * <p>Weights are row-major: {@code w[i * N + j]} is the arc from node j into node i. One
 * update computes, for every node at once, {@code tmp_i = in_i + Σ_j w[i][j] · node_j}
 * (with {@code in_i = s(input_i)} for i &lt; N - 1 and 0 for the last node) and then
 * {@code node_i = s(tmp_i)}. Nodes start at 0. {@link #think} performs the original's two
 * updates per physics step.
 *
 * <p>Not thread-safe: each evaluation owns its brain. The weights are copied in and never
 * change; the node state is the only mutable part, and no allocation happens per step.
 */
public final class Brain {
    /** How many synchronous updates the original ran per physics step. */
    public static final int UPDATES_PER_STEP = 2;

    private final int nodes;
    private final double[] weights;
    private final double[] state;
    private final double[] next;
    private final double[] squashedInputs;

    /**
     * @param weights N x N weights, row-major; copied
     * @throws IllegalArgumentException if the length is not a positive square or a weight is not finite
     */
    public Brain(double[] weights) {
        this.nodes = sideOf(weights.length);
        for (double w : weights) {
            if (!Double.isFinite(w)) {
                throw new IllegalArgumentException("weight is not finite: " + w);
            }
        }
        this.weights = weights.clone();
        this.state = new double[nodes];
        this.next = new double[nodes];
        this.squashedInputs = new double[nodes];
    }

    /** The side N of a square genotype of {@code length} weights. */
    public static int sideOf(int length) {
        int side = (int) Math.round(Math.sqrt(length));
        if (length < 1 || side * side != length) {
            throw new IllegalArgumentException("genotype length " + length + " is not a square N x N");
        }
        return side;
    }

    /** Number of nodes N. */
    public int nodes() {
        return nodes;
    }

    /** Number of sensor inputs, N - 1. */
    public int inputs() {
        return nodes - 1;
    }

    /**
     * Reads the sensors and runs the original's two synchronous updates.
     *
     * @param sensors N - 1 raw sensor values (y-differences in original pixels)
     */
    public void think(double[] sensors) {
        if (sensors.length != nodes - 1) {
            throw new IllegalArgumentException("expected " + (nodes - 1) + " sensors, got " + sensors.length);
        }
        for (int i = 0; i < nodes - 1; i++) {
            squashedInputs[i] = Squash.apply(sensors[i]);
        }
        squashedInputs[nodes - 1] = 0.0;
        for (int u = 0; u < UPDATES_PER_STEP; u++) {
            update();
        }
    }

    private void update() {
        for (int i = 0; i < nodes; i++) {
            double sum = squashedInputs[i];
            int row = i * nodes;
            for (int j = 0; j < nodes; j++) {
                sum += weights[row + j] * state[j];
            }
            next[i] = Squash.apply(sum);
        }
        System.arraycopy(next, 0, state, 0, nodes);
    }

    /** Node i's value, in [-1, 1]. */
    public double node(int i) {
        return state[i];
    }

    /** Input i as the nodes receive it, squashed into [-1, 1]; the last node has none (0). */
    public double input(int i) {
        return squashedInputs[i];
    }

    /** Weight of the arc from node {@code from} into node {@code to}. */
    public double weight(int to, int from) {
        return weights[to * nodes + from];
    }

    /** The target angle of output i (0 .. N - 2), node_i · π, in radians. */
    public double targetAngle(int i) {
        if (i < 0 || i >= nodes - 1) {
            throw new IndexOutOfBoundsException("output " + i);
        }
        return state[i] * Math.PI;
    }

    /** A copy of the current node values. */
    public double[] state() {
        return state.clone();
    }

    @Override
    public String toString() {
        return "Brain" + Arrays.toString(state);
    }
}
