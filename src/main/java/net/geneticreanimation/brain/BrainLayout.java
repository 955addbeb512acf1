package net.geneticreanimation.brain;

import net.geneticreanimation.base.Parameter;

/**
 * How a brain is wired, in the original's Hopfield style: every node has a weighted arc to and
 * from every node (self included); input k is added to node k, output k is read from node k.
 * So the inputs and the outputs share the first nodes, and the net needs
 * max(inputs, outputs) nodes plus {@code freeNodes} that only feed back. The original has 4
 * inputs, 4 outputs and 1 free node: 5 nodes, 25 weights. The genome length is derived here
 * and nowhere else. Immutable.
 *
 * @param inputs    values the sensors give each step, fed to nodes 0..inputs-1; at least 1
 * @param outputs   joints the brain drives, read from nodes 0..outputs-1; at least 1
 * @param freeNodes nodes beyond those, {@code 0..}{@link #MAX_FREE_NODES}
 */
public record BrainLayout(int inputs, int outputs, int freeNodes) {
    public static final int MAX_FREE_NODES = 50;

    public static final Parameter FREE_NODES = Parameter.whole("free-nodes", 0, MAX_FREE_NODES, "1", "N",
            "Brain nodes beyond those the inputs and joints need (nodes = max(inputs, joints) + free-nodes; the "
            + "original's 1 gives its 5 nodes). Every node connects to every node.").labelled("free brain nodes");
    /** The original's: a worm of 5 segments, 4 height sensors, 4 joints, one node more. */
    public static final BrainLayout ORIGINAL = new BrainLayout(4, 4, 1);

    public BrainLayout {
        if (inputs < 1 || outputs < 1) {
            throw new IllegalArgumentException("a brain needs at least one input and one output, was "
                    + inputs + " and " + outputs);
        }
        FREE_NODES.check(freeNodes);
    }

    /** The original's rule for a square genome of N x N weights: N - 1 inputs and outputs, one free node. */
    public static BrainLayout original(int nodes) {
        return new BrainLayout(nodes - 1, nodes - 1, 1);
    }

    /** Number of nodes. */
    public int nodes() {
        return Math.max(inputs, outputs) + freeNodes;
    }

    /** Number of weights, nodes x nodes, row-major: the genome length. */
    public int genomeLength() {
        return nodes() * nodes();
    }
}
