package net.geneticreanimation.brain;

import java.util.Arrays;

/**
 * The original's Hopfield-style net: N fully connected nodes (self-arcs included), wired by a
 * {@link BrainLayout} (the original: N - 1 sensor inputs and outputs), synchronous updates,
 * outputs scaled by π.
 *
 * <p>Weights are row-major: {@code w[i * N + j]} is the arc from node j into node i. One
 * update computes, for every node at once, {@code tmp_i = in_i + Σ_j w[i][j] · node_j}
 * (with {@code in_i = s(input_i)} for the layout's inputs and 0 for the other nodes) and then
 * {@code node_i = s(tmp_i)}. Nodes start at 0. {@link #think} performs the original's two
 * updates per physics step.
 *
 * <p>Not thread-safe: each evaluation owns its brain. The weights are copied in and never
 * change; the node state is the only mutable part, and no allocation happens per step.
 */
public final class Brain {
    /** How many synchronous updates the original ran per physics step. */
    public static final int UPDATES_PER_STEP = 2;

    private final BrainLayout layout;
    private final int nodes;
    private final double[] weights;
    private final double[] state;
    private final double[] next;
    private final double[] squashedInputs;

    /**
     * A brain wired by the original's rule ({@link BrainLayout#original}) for its N x N weights.
     *
     * @param weights N x N weights, row-major; copied
     * @throws IllegalArgumentException if the length is not a square of at least 2 or a weight is not finite
     */
    public Brain(double[] weights) {
        this(BrainLayout.original(sideOf(weights.length)), weights);
    }

    /**
     * @param layout  how inputs and outputs attach to the nodes
     * @param weights the layout's nodes x nodes weights, row-major; copied
     * @throws IllegalArgumentException if the length does not fit the layout or a weight is not finite
     */
    public Brain(BrainLayout layout, double[] weights) {
        if (weights.length != layout.genomeLength()) {
            throw new IllegalArgumentException("the brain has " + layout.nodes() + " nodes and needs "
                    + layout.genomeLength() + " weights, got " + weights.length);
        }
        this.layout = layout;
        this.nodes = layout.nodes();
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

    /** Number of sensor inputs. */
    public int inputs() {
        return layout.inputs();
    }

    public BrainLayout layout() {
        return layout;
    }

    /**
     * Reads the sensors and runs the original's two synchronous updates.
     *
     * @param sensors the layout's number of raw sensor values (the original: y-differences in pixels)
     */
    public void think(double[] sensors) {
        int inputs = layout.inputs();
        if (sensors.length != inputs) {
            throw new IllegalArgumentException("expected " + inputs + " sensors, got " + sensors.length);
        }
        for (int i = 0; i < inputs; i++) {
            squashedInputs[i] = Squash.apply(sensors[i]);
        }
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

    /** Input i as the nodes receive it, squashed into [-1, 1]; nodes without an input read 0. */
    public double input(int i) {
        return squashedInputs[i];
    }

    /** Weight of the arc from node {@code from} into node {@code to}. */
    public double weight(int to, int from) {
        return weights[to * nodes + from];
    }

    /** Output i's node value, in [-1, 1]: what each joint drive maps to its own command. */
    public double output(int i) {
        if (i < 0 || i >= layout.outputs()) {
            throw new IndexOutOfBoundsException("output " + i);
        }
        return state[i];
    }

    /** The target angle of output i (0 .. outputs - 1), node_i · π, in radians. */
    public double targetAngle(int i) {
        if (i < 0 || i >= layout.outputs()) {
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
