package net.geneticreanimation.render;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.brain.BrainLayout;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.SensorKind;

/**
 * What each node of a brain is for, in words: the input it receives (its kind and which joint
 * or segment it senses), the joint it drives, or neither (a free node). Input k goes to node k
 * and output k is read from node k ({@link BrainLayout}): with one output per gap node k drives
 * joint k; with the muscles' two, node k drives the top (k even) or bottom muscle of joint k / 2.
 * Immutable.
 *
 * @param inputs        the input each node receives, or null where none
 * @param joints        how many outputs the brain has: nodes 0..joints-1 drive the joints
 * @param outputsPerGap outputs per joint, 1 or 2 (the muscles)
 */
public record NodeRoles(List<String> inputs, int joints, int outputsPerGap) {
    public NodeRoles {
        inputs = java.util.Collections.unmodifiableList(new ArrayList<>(inputs));
    }

    /** Roles of a brain whose every joint takes one output. */
    public NodeRoles(List<String> inputs, int joints) {
        this(inputs, joints, 1);
    }

    /** The roles of the brain of a worm built from {@code blueprint}. */
    public static NodeRoles of(Blueprint blueprint) {
        BrainLayout layout = blueprint.brain();
        List<String> inputs = new ArrayList<>();
        for (SensorKind kind : blueprint.sensors().kinds()) {
            int count = kind.count(blueprint.body());
            for (int k = 1; k <= count; k++) {
                inputs.add(kind.label(blueprint.body(), k));
            }
        }
        while (inputs.size() < layout.nodes()) {
            inputs.add(null);
        }
        return new NodeRoles(inputs, layout.outputs(), blueprint.hasMuscles() ? 2 : 1);
    }

    public int nodes() {
        return inputs.size();
    }

    /** Whether node {@code i} drives a joint. */
    public boolean drivesJoint(int i) {
        return i < joints;
    }

    /**
     * The joint node {@code i} drives (0: between the first two segments), or -1 if it drives
     * none: with the muscles' two outputs per joint, nodes 2j and 2j + 1 both drive joint j.
     */
    public int jointOf(int i) {
        return drivesJoint(i) ? i / outputsPerGap : -1;
    }

    /** Whether node {@code i} drives one of a gap's two muscles, not a bending joint's angle. */
    public boolean drivesMuscle(int i) {
        return drivesJoint(i) && outputsPerGap == 2;
    }

    public boolean hasInput(int i) {
        return inputs.get(i) != null;
    }

    /** E.g. "node 2: input height at joint 3, drives joint 3", or "node 4: free". */
    public String describe(int i) {
        List<String> parts = new ArrayList<>();
        if (hasInput(i)) {
            parts.add("input " + inputs.get(i));
        }
        if (drivesMuscle(i)) {
            parts.add("drives the " + (i % 2 == 0 ? "top" : "bottom") + " muscle of joint " + (jointOf(i) + 1));
        } else if (drivesJoint(i)) {
            parts.add("drives joint " + (jointOf(i) + 1));
        }
        return "node " + i + ": " + (parts.isEmpty() ? "free (only feeds back)" : String.join(", ", parts));
    }
}
