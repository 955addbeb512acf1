package net.geneticreanimation.creature;

import java.util.Objects;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.brain.BrainLayout;

/**
 * What a run's creatures are built from: the body, what the brain senses, the run's joint (the
 * drive of every joint the body does not give one of its own) and how many nodes the brain has
 * beyond those its inputs and outputs need. The brain's wiring, and so the genome length,
 * follow from these in {@link #brain}: one input per sensor value, and per joint, in the
 * body's order, as many outputs as its drive takes (1, a rest angle; the muscles' 2). The
 * original is {@link #ORIGINAL}: the 5-segment worm, height sensors, its rod and spring, one
 * free node, a brain of 5 nodes and 25 weights. Immutable.
 *
 * @param body      the body
 * @param sensors   what the brain is fed each step
 * @param freeNodes nodes beyond max(inputs, outputs)
 * @param joint     the run's joint kind, for every joint without a drive of its own
 * @param evolvesBody whether genomes carry body genes after the weights ({@link BodyGenes}):
 *                  {@code body} is then the starting body, and each genome's own is
 *                  {@link #expressedIn}
 */
public record Blueprint(BodyDefinition body, Sensors sensors, int freeNodes, JointKind joint, boolean evolvesBody) {
    /** The run's joint, for every joint without a drive of its own. */
    public static final Parameter JOINT = Parameter.typed("joint", "original", "KIND",
            "How each gap between two parts is joined and driven: " + JointKind.described()
            + "; see docs/model.md.");
    public static final Parameter EVOLVE_BODY = Parameter.typed("evolve-body", "false", "BOOLEAN",
            "Evolve the body with the brain: each genome carries, after the weights, a width and a height gene "
            + "per part and a place gene per joint, which make its own body from the body above (each side from "
            + "half to one and a half times the start). See docs/evolving-bodies.md.");
    public static final Blueprint ORIGINAL = new Blueprint(BodyDefinition.WORM, Sensors.ORIGINAL, 1, JointKind.ORIGINAL,
            false);

    public Blueprint {
        Objects.requireNonNull(body, "body");
        Objects.requireNonNull(sensors, "sensors");
        Objects.requireNonNull(joint, "joint");
        brainOf(body, sensors, freeNodes, joint);
    }

    /** A builder that starts from the original's blueprint ({@link #ORIGINAL}): set only what differs. */
    public static Builder builder() {
        return new Builder(ORIGINAL);
    }

    /** A builder that starts from this blueprint. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** This blueprint with the run's joint {@code kind}. */
    public Blueprint forJoint(JointKind kind) {
        return new Blueprint(body, sensors, freeNodes, kind, evolvesBody);
    }

    /** This blueprint with another (fixed) body. */
    public Blueprint withBody(BodyDefinition other) {
        return new Blueprint(other, sensors, freeNodes, joint, false);
    }

    /** This blueprint with its body evolving from {@code body} (true) or fixed (false). */
    public Blueprint evolvingBody(boolean evolves) {
        return new Blueprint(body, sensors, freeNodes, joint, evolves);
    }

    /** The body genes of this blueprint's genomes: {@link BodyGenes#count()} of them when the body evolves, else none. */
    public int bodyGenes() {
        return evolvesBody ? new BodyGenes(body).count() : 0;
    }

    /**
     * The blueprint of the creature {@code genes} make: this one when the body is fixed, else
     * one with the body the genes after the weights express ({@link BodyGenes}), fixed.
     */
    public Blueprint expressedIn(double[] genes) {
        if (!evolvesBody) {
            return this;
        }
        return withBody(new BodyGenes(body).express(genes, brain().genomeLength()));
    }

    /** The brain's weights of {@code genes}: the first {@link #brain()}'s genome length of them. */
    public double[] weights(double[] genes) {
        return java.util.Arrays.copyOf(genes, brain().genomeLength());
    }

    private static BrainLayout brainOf(BodyDefinition body, Sensors sensors, int freeNodes, JointKind joint) {
        return new BrainLayout(sensors.count(body), body.outputs(joint), freeNodes);
    }

    /** Joint j's drive: its own, or the run's. */
    public JointKind driveOf(int j) {
        return body.driveOf(j, joint);
    }

    /** The joint brain output k drives. */
    public int jointOfOutput(int output) {
        int first = 0;
        for (int j = 0; j < body.jointCount(); j++) {
            int next = first + driveOf(j).outputsPerGap();
            if (output < next) {
                return j;
            }
            first = next;
        }
        throw new IndexOutOfBoundsException("output " + output + " of " + first);
    }

    /** Joint j's first brain output. */
    public int firstOutput(int j) {
        int first = 0;
        for (int k = 0; k < j; k++) {
            first += driveOf(k).outputsPerGap();
        }
        return first;
    }

    /** Whether some joint takes two outputs (muscles): the messages about brain sizes name the joint then. */
    public boolean hasMuscles() {
        for (int j = 0; j < body.jointCount(); j++) {
            if (driveOf(j).outputsPerGap() != 1) {
                return true;
            }
        }
        return false;
    }

    /**
     * The brain's wiring: one input per sensor value, the joints' outputs in order, nodes =
     * max(inputs, outputs) + free nodes.
     */
    public BrainLayout brain() {
        return brainOf(body, sensors, freeNodes, joint);
    }

    /** The number of genes a genome for these creatures has: the weights, then any body genes. */
    public int genomeLength() {
        return brain().genomeLength() + bodyGenes();
    }

    /**
     * A blueprint by name, one component at a time, the others as they started; {@link #build}
     * checks them. Not thread-safe: a builder belongs to the code that fills it.
     */
    public static final class Builder {
        private BodyDefinition body;
        private Sensors sensors;
        private int freeNodes;
        private JointKind joint;
        private boolean evolvesBody;

        private Builder(Blueprint from) {
            body = from.body;
            sensors = from.sensors;
            freeNodes = from.freeNodes;
            joint = from.joint;
            evolvesBody = from.evolvesBody;
        }

        public Builder body(BodyDefinition value) {
            body = value;
            return this;
        }

        public Builder sensors(Sensors value) {
            sensors = value;
            return this;
        }

        public Builder freeNodes(int value) {
            freeNodes = value;
            return this;
        }

        /** The run's joint: the drive of every joint the body does not give one of its own. */
        public Builder joint(JointKind value) {
            joint = value;
            return this;
        }

        public Builder evolvesBody(boolean value) {
            evolvesBody = value;
            return this;
        }

        /** The blueprint, checked: an {@link IllegalArgumentException} names the first problem. */
        public Blueprint build() {
            return new Blueprint(body, sensors, freeNodes, joint, evolvesBody);
        }
    }
}
