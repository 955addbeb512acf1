package net.geneticreanimation.creature;

import java.util.Objects;
import net.geneticreanimation.brain.BrainLayout;

/**
 * What a run's creatures are built from: the body's shape, what the brain senses, how many
 * brain outputs drive each gap (the joint's {@link JointKind#outputsPerGap}: 1, or 2 for the
 * muscles), and how many nodes the brain has beyond those its inputs and outputs need. The
 * brain's wiring, and so the genome length, follow from these in {@link #brain}. The original
 * is {@link #ORIGINAL}: 5 segments, height sensors, one output per gap, one free node, a brain
 * of 5 nodes and 25 weights. Immutable.
 *
 * @param body          the body's shape
 * @param sensors       what the brain is fed each step
 * @param freeNodes     nodes beyond max(inputs, outputs)
 * @param outputsPerGap brain outputs per gap, 1 or 2
 */
public record Blueprint(BodyPlan body, Sensors sensors, int freeNodes, int outputsPerGap) {
    public static final Blueprint ORIGINAL = new Blueprint(BodyPlan.ORIGINAL, Sensors.ORIGINAL, 1);

    public Blueprint {
        Objects.requireNonNull(body, "body");
        Objects.requireNonNull(sensors, "sensors");
        if (outputsPerGap < 1 || outputsPerGap > 2) {
            throw new IllegalArgumentException("a gap is driven by 1 or 2 outputs, not " + outputsPerGap);
        }
        brainOf(body, sensors, freeNodes, outputsPerGap);
    }

    /** A blueprint whose joints take one output per gap, as every joint but the muscles does. */
    public Blueprint(BodyPlan body, Sensors sensors, int freeNodes) {
        this(body, sensors, freeNodes, 1);
    }

    /** This blueprint for a joint of {@code kind}: with its outputs per gap. */
    public Blueprint forJoint(JointKind kind) {
        return new Blueprint(body, sensors, freeNodes, kind.outputsPerGap());
    }

    private static BrainLayout brainOf(BodyPlan body, Sensors sensors, int freeNodes, int outputsPerGap) {
        return new BrainLayout(sensors.count(body), body.joints() * outputsPerGap, freeNodes);
    }

    /**
     * The brain's wiring: one input per sensor value, outputs per gap times the joints (output
     * k drives gap k / outputsPerGap), nodes = max(inputs, outputs) + free nodes.
     */
    public BrainLayout brain() {
        return brainOf(body, sensors, freeNodes, outputsPerGap);
    }

    /** The number of weights a genome for these creatures has. */
    public int genomeLength() {
        return brain().genomeLength();
    }
}
