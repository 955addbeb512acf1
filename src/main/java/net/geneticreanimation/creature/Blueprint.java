package net.geneticreanimation.creature;

import java.util.Objects;
import net.geneticreanimation.brain.BrainLayout;

/**
 * What a run's creatures are built from: the body's shape, what the brain senses, and how many
 * nodes it has beyond those its inputs and joints need. The brain's wiring, and so the genome
 * length, follow from these in {@link #brain}. The original is {@link #ORIGINAL}: 5 segments,
 * height sensors, one free node, a brain of 5 nodes and 25 weights. Immutable.
 *
 * @param body      the body's shape
 * @param sensors   what the brain is fed each step
 * @param freeNodes nodes beyond max(inputs, joints)
 */
public record Blueprint(BodyPlan body, Sensors sensors, int freeNodes) {
    public static final Blueprint ORIGINAL = new Blueprint(BodyPlan.ORIGINAL, Sensors.ORIGINAL, 1);

    public Blueprint {
        Objects.requireNonNull(body, "body");
        Objects.requireNonNull(sensors, "sensors");
        brainOf(body, sensors, freeNodes);
    }

    private static BrainLayout brainOf(BodyPlan body, Sensors sensors, int freeNodes) {
        return new BrainLayout(sensors.count(body), body.joints(), freeNodes);
    }

    /** The brain's wiring: one input per sensor value, one output per joint. */
    public BrainLayout brain() {
        return brainOf(body, sensors, freeNodes);
    }

    /** The number of weights a genome for these creatures has. */
    public int genomeLength() {
        return brain().genomeLength();
    }
}
