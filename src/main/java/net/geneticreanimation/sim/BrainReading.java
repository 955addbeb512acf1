package net.geneticreanimation.sim;

/**
 * The brain at one step of a replay: each node's value and each input as the nodes received
 * it (both in [-1, 1]), for a view of the net at work. Any size: as many nodes as the genome
 * makes. Immutable; the arrays are copied in and out.
 *
 * @param nodes  node values, one per node
 * @param inputs squashed inputs, one per node (the nodes without a sensor receive 0)
 */
public record BrainReading(double[] nodes, double[] inputs) {
    /** No reading: a frame made without one. */
    public static final BrainReading NONE = new BrainReading(new double[0], new double[0]);

    public BrainReading {
        if (inputs.length != nodes.length) {
            throw new IllegalArgumentException("a reading has one input per node: " + nodes.length + " nodes, "
                    + inputs.length + " inputs");
        }
        nodes = nodes.clone();
        inputs = inputs.clone();
    }

    public int size() {
        return nodes.length;
    }

    public double node(int i) {
        return nodes[i];
    }

    public double input(int i) {
        return inputs[i];
    }

    @Override
    public double[] nodes() {
        return nodes.clone();
    }

    @Override
    public double[] inputs() {
        return inputs.clone();
    }
}
