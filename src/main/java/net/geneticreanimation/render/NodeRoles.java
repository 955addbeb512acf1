package net.geneticreanimation.render;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import net.geneticreanimation.brain.BrainLayout;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.SensorKind;

/**
 * What each node of a brain is for, in words: the input it receives (its kind and which joint
 * or part it senses), the joint it drives, or neither (a free node). Input k goes to node k
 * and output k is read from node k ({@link BrainLayout}); the outputs are the joints', joint
 * after joint, each as many as its drive takes ({@link Blueprint#jointOfOutput}): one, a rest
 * angle, or the muscles' two, the top muscle's then the bottom one's. A worm's joints are named
 * by number from 1, any other body's by their names in its body file. Immutable.
 *
 * @param inputs  the input each node receives, or null where none
 * @param outputs what each output node drives, node k the k-th; the nodes after them drive nothing
 */
public record NodeRoles(List<String> inputs, List<Output> outputs) {
    /**
     * What one output node drives.
     *
     * @param joint  the joint's index in its body (0: a worm's between its first two segments)
     * @param name   the joint as a description names it: a worm's number from 1, another body's name
     * @param muscle for a muscle's output, which: 0 the top muscle, 1 the bottom; −1 for a joint's angle
     */
    public record Output(int joint, String name, int muscle) {
    }

    public NodeRoles {
        inputs = Collections.unmodifiableList(new ArrayList<>(inputs));
        outputs = List.copyOf(outputs);
    }

    /**
     * Roles of a worm's brain whose {@code joints} joints each take {@code outputsPerGap}
     * outputs (1, or the muscles' 2): {@code joints} here counts the output nodes.
     */
    public NodeRoles(List<String> inputs, int joints, int outputsPerGap) {
        this(inputs, numbered(joints, outputsPerGap));
    }

    /** Roles of a brain whose every joint takes one output. */
    public NodeRoles(List<String> inputs, int joints) {
        this(inputs, joints, 1);
    }

    private static List<Output> numbered(int outputs, int outputsPerGap) {
        List<Output> list = new ArrayList<>(outputs);
        for (int k = 0; k < outputs; k++) {
            int joint = k / outputsPerGap;
            list.add(new Output(joint, Integer.toString(joint + 1), outputsPerGap == 2 ? k % 2 : -1));
        }
        return list;
    }

    /** The roles of the brain of an animal built from {@code blueprint}. */
    public static NodeRoles of(Blueprint blueprint) {
        BrainLayout layout = blueprint.brain();
        BodyDefinition body = blueprint.body();
        List<String> inputs = new ArrayList<>();
        for (SensorKind kind : blueprint.sensors().kinds()) {
            int count = kind.count(body);
            for (int k = 1; k <= count; k++) {
                inputs.add(kind.label(body, k));
            }
        }
        while (inputs.size() < layout.nodes()) {
            inputs.add(null);
        }
        boolean worm = body.isWorm();
        List<Output> outputs = new ArrayList<>(layout.outputs());
        for (int k = 0; k < layout.outputs(); k++) {
            int joint = blueprint.jointOfOutput(k);
            String name = worm ? Integer.toString(joint + 1) : body.joint(joint).name();
            boolean muscle = blueprint.driveOf(joint).outputsPerGap() == 2;
            outputs.add(new Output(joint, name, muscle ? k - blueprint.firstOutput(joint) : -1));
        }
        return new NodeRoles(inputs, outputs);
    }

    public int nodes() {
        return inputs.size();
    }

    /** Whether node {@code i} drives a joint. */
    public boolean drivesJoint(int i) {
        return i < outputs.size();
    }

    /**
     * The joint node {@code i} drives (its index in the body; a worm's 0 is between its first
     * two segments), or -1 if it drives none: both outputs of a muscle joint drive that joint.
     */
    public int jointOf(int i) {
        return drivesJoint(i) ? outputs.get(i).joint() : -1;
    }

    /** Whether node {@code i} drives one of a gap's two muscles, not a bending joint's angle. */
    public boolean drivesMuscle(int i) {
        return drivesJoint(i) && outputs.get(i).muscle() >= 0;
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
            parts.add("drives the " + (outputs.get(i).muscle() == 0 ? "top" : "bottom") + " muscle of joint "
                    + outputs.get(i).name());
        } else if (drivesJoint(i)) {
            parts.add("drives joint " + outputs.get(i).name());
        }
        return "node " + i + ": " + (parts.isEmpty() ? "free (only feeds back)" : String.join(", ", parts));
    }
}
