package net.geneticreanimation.gui.editor;

import java.util.List;
import java.util.TreeSet;

/**
 * What is selected in the body editor: some parts and some joints, by index, each list sorted
 * and without repeats (so that commands on a selection act in the body's own order). Immutable.
 *
 * @param parts  indices of the selected parts, ascending
 * @param joints indices of the selected joints, ascending
 */
public record Selection(List<Integer> parts, List<Integer> joints) {
    public static final Selection NONE = new Selection(List.of(), List.of());

    public Selection {
        parts = List.copyOf(new TreeSet<>(parts));
        joints = List.copyOf(new TreeSet<>(joints));
    }

    public static Selection part(int i) {
        return new Selection(List.of(i), List.of());
    }

    public static Selection joint(int j) {
        return new Selection(List.of(), List.of(j));
    }

    public boolean isEmpty() {
        return parts.isEmpty() && joints.isEmpty();
    }

    public boolean hasPart(int i) {
        return parts.contains(i);
    }

    public boolean hasJoint(int j) {
        return joints.contains(j);
    }

    /** This selection with part i added, or taken out if it was in. */
    public Selection togglePart(int i) {
        TreeSet<Integer> set = new TreeSet<>(parts);
        if (!set.remove(i)) {
            set.add(i);
        }
        return new Selection(List.copyOf(set), joints);
    }

    /** This selection with joint j added, or taken out if it was in. */
    public Selection toggleJoint(int j) {
        TreeSet<Integer> set = new TreeSet<>(joints);
        if (!set.remove(j)) {
            set.add(j);
        }
        return new Selection(parts, List.copyOf(set));
    }

    /** This selection without the indices {@code draft} does not have (after an undo, say). */
    public Selection within(BodyDraft draft) {
        return new Selection(parts.stream().filter(i -> i < draft.parts().size()).toList(),
                joints.stream().filter(j -> j < draft.joints().size()).toList());
    }
}
