package net.geneticreanimation.gui.editor;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyDefinition.AngleLimits;
import net.geneticreanimation.creature.BodyDefinition.Joint;
import net.geneticreanimation.creature.BodyDefinition.Part;
import net.geneticreanimation.creature.BodyDefinition.Problem;
import net.geneticreanimation.creature.JointKind;

/**
 * A body being edited: the parts, joints and tracked part of a {@link BodyDefinition}, which it
 * may not be yet (too few parts, an overlap, a joint out of its gap). Every command returns a new
 * draft; none refuses a value, however wrong: what is wrong is the draft's {@link #problem}, in
 * the body file's own words, so the editor can flag it and keep going. Immutable.
 *
 * @param name    the body's name (its file's, without {@code .body})
 * @param parts   the parts, in the file's order
 * @param joints  the joints, in the file's order, naming parts by index
 * @param tracked the index of the tracked part, or −1 for none yet
 * @param header  the comment lines at the top of the body's file, kept as they were
 */
public record BodyDraft(String name, List<Part> parts, List<Joint> joints, int tracked, List<String> header) {
    public BodyDraft {
        Objects.requireNonNull(name, "name");
        parts = List.copyOf(parts);
        joints = List.copyOf(joints);
        header = List.copyOf(header);
    }

    /** A body with nothing in it yet. */
    public static BodyDraft empty(String name) {
        return new BodyDraft(name, List.of(), List.of(), -1, List.of());
    }

    /** {@code body} to edit, with the comment lines that head its file. */
    public static BodyDraft of(BodyDefinition body, List<String> header) {
        return new BodyDraft(body.name(), body.parts(), body.joints(), body.tracked(), header);
    }

    /**
     * What keeps this draft from being a body, if anything: the first part, joint or track line
     * at fault and why, worded as the body file's reader words it.
     */
    public Optional<Problem> problem() {
        if (tracked < 0 && parts.size() >= BodyDefinition.MIN_PARTS) {
            Optional<Problem> other = BodyDefinition.problem(name, parts, joints, 0);
            if (other.isPresent()) {
                return other.map(this::worded);
            }
            return Optional.of(new Problem(Problem.Element.TRACK, 0,
                    "has no track line: 'track PART' names the part whose travel is the fitness"));
        }
        return BodyDefinition.problem(name, parts, joints, tracked).map(this::worded);
    }

    /** The reader's fuller words for a part left unjoined: how many joints there are for how many parts. */
    private Problem worded(Problem found) {
        if (found.element() == Problem.Element.PART && found.message().contains("is not joined")
                && joints.size() < parts.size() - 1) {
            return new Problem(found.element(), found.index(), found.message() + "; it has " + joints.size()
                    + (joints.size() == 1 ? " joint" : " joints") + " for " + parts.size() + " parts, needs "
                    + (parts.size() - 1));
        }
        return found;
    }

    /** The body this draft is, if it has no problem. */
    public Optional<BodyDefinition> body() {
        if (problem().isPresent()) {
            return Optional.empty();
        }
        return Optional.of(new BodyDefinition(name, parts, joints, tracked));
    }

    public BodyDraft named(String newName) {
        return new BodyDraft(newName, parts, joints, tracked, header);
    }

    /** This draft with part {@code part} added at the end; the first part added is tracked until another is marked. */
    public BodyDraft addPart(Part part) {
        List<Part> more = new ArrayList<>(parts);
        more.add(part);
        return new BodyDraft(name, more, joints, tracked < 0 ? more.size() - 1 : tracked, header);
    }

    /** A new part of these measures, with a name no part has yet ({@code p0}, {@code p1}, ...). */
    public BodyDraft addPart(double widthPx, double heightPx, double xPx, double yPx) {
        return addPart(new Part(freeName("p", partNames()), widthPx, heightPx, clean(xPx), clean(yPx), 0, 1));
    }

    /** This draft with part i replaced by {@code part}. */
    public BodyDraft withPart(int i, Part part) {
        List<Part> changed = new ArrayList<>(parts);
        changed.set(i, part);
        return new BodyDraft(name, changed, joints, tracked, header);
    }

    /** Part i with its centre at (x, y). */
    public BodyDraft placePart(int i, double xPx, double yPx) {
        Part p = parts.get(i);
        return withPart(i, new Part(p.name(), p.widthPx(), p.heightPx(), clean(xPx), clean(yPx), p.angle(), p.density()));
    }

    /** Part i of this width and height, its centre where it was. */
    public BodyDraft resizePart(int i, double widthPx, double heightPx) {
        Part p = parts.get(i);
        return withPart(i, new Part(p.name(), widthPx, heightPx, p.xPx(), p.yPx(), p.angle(), p.density()));
    }

    /** Part i turned to {@code angle}, radians, about its centre. */
    public BodyDraft rotatePart(int i, double angle) {
        Part p = parts.get(i);
        return withPart(i, new Part(p.name(), p.widthPx(), p.heightPx(), p.xPx(), p.yPx(), clean(angle), p.density()));
    }

    public BodyDraft renamePart(int i, String newName) {
        Part p = parts.get(i);
        return withPart(i, new Part(newName, p.widthPx(), p.heightPx(), p.xPx(), p.yPx(), p.angle(), p.density()));
    }

    public BodyDraft densityOf(int i, double density) {
        Part p = parts.get(i);
        return withPart(i, new Part(p.name(), p.widthPx(), p.heightPx(), p.xPx(), p.yPx(), p.angle(), density));
    }

    /** Part i is the tracked one. */
    public BodyDraft track(int i) {
        Objects.checkIndex(i, parts.size());
        return new BodyDraft(name, parts, joints, i, header);
    }

    /** A joint from part a to part b at the point (x, y), with the run's drive, named as no joint is yet. */
    public BodyDraft addJoint(int a, int b, double xPx, double yPx) {
        Objects.checkIndex(a, parts.size());
        Objects.checkIndex(b, parts.size());
        List<Joint> more = new ArrayList<>(joints);
        more.add(new Joint(freeName("j", jointNames()), a, b, clean(xPx), clean(yPx), Optional.empty(),
                Optional.empty()));
        return new BodyDraft(name, parts, more, tracked, header);
    }

    /** This draft with joint j replaced by {@code joint}. */
    public BodyDraft withJoint(int j, Joint joint) {
        List<Joint> changed = new ArrayList<>(joints);
        changed.set(j, joint);
        return new BodyDraft(name, parts, changed, tracked, header);
    }

    /** Joint j's point at (x, y). */
    public BodyDraft placeJoint(int j, double xPx, double yPx) {
        Joint k = joints.get(j);
        return withJoint(j, new Joint(k.name(), k.partA(), k.partB(), clean(xPx), clean(yPx), k.drive(), k.limits()));
    }

    public BodyDraft renameJoint(int j, String newName) {
        Joint k = joints.get(j);
        return withJoint(j, new Joint(newName, k.partA(), k.partB(), k.xPx(), k.yPx(), k.drive(), k.limits()));
    }

    /** Joint j driven by {@code drive} (empty: the run's); its limits go with a drive that has none. */
    public BodyDraft drive(int j, Optional<JointKind> drive) {
        Joint k = joints.get(j);
        Optional<AngleLimits> limits = drive.isPresent() && drive.get().hasLimits() ? k.limits() : Optional.empty();
        return withJoint(j, new Joint(k.name(), k.partA(), k.partB(), k.xPx(), k.yPx(), drive, limits));
    }

    /** Joint j bending within {@code limits}, or freely. */
    public BodyDraft limits(int j, Optional<AngleLimits> limits) {
        Joint k = joints.get(j);
        return withJoint(j, new Joint(k.name(), k.partA(), k.partB(), k.xPx(), k.yPx(), k.drive(), limits));
    }

    /**
     * The selected parts and joints moved by (dx, dy): a joint moves when it is selected or
     * both its parts are, so that a leg moved whole keeps its knee.
     */
    public BodyDraft move(Selection selection, double dx, double dy) {
        List<Part> moved = new ArrayList<>(parts);
        for (int i : selection.parts()) {
            Part p = parts.get(i);
            moved.set(i, new Part(p.name(), p.widthPx(), p.heightPx(), clean(p.xPx() + dx), clean(p.yPx() + dy),
                    p.angle(), p.density()));
        }
        List<Joint> movedJoints = new ArrayList<>(joints);
        for (int j = 0; j < joints.size(); j++) {
            Joint k = joints.get(j);
            if (selection.hasJoint(j) || selection.hasPart(k.partA()) && selection.hasPart(k.partB())) {
                movedJoints.set(j, new Joint(k.name(), k.partA(), k.partB(), clean(k.xPx() + dx), clean(k.yPx() + dy),
                        k.drive(), k.limits()));
            }
        }
        return new BodyDraft(name, moved, movedJoints, tracked, header);
    }

    /**
     * The draft without the selected parts and joints, and without the joints of the parts
     * deleted. The tracked part deleted leaves none tracked.
     */
    public BodyDraft delete(Selection selection) {
        int[] newIndex = new int[parts.size()];
        List<Part> kept = new ArrayList<>();
        for (int i = 0; i < parts.size(); i++) {
            if (selection.hasPart(i)) {
                newIndex[i] = -1;
            } else {
                newIndex[i] = kept.size();
                kept.add(parts.get(i));
            }
        }
        List<Joint> keptJoints = new ArrayList<>();
        for (int j = 0; j < joints.size(); j++) {
            Joint k = joints.get(j);
            if (!selection.hasJoint(j) && newIndex[k.partA()] >= 0 && newIndex[k.partB()] >= 0) {
                keptJoints.add(new Joint(k.name(), newIndex[k.partA()], newIndex[k.partB()], k.xPx(), k.yPx(),
                        k.drive(), k.limits()));
            }
        }
        return new BodyDraft(name, kept, keptJoints, tracked < 0 ? -1 : newIndex[tracked], header);
    }

    /** The selected parts copied, moved by (dx, dy), with copies of the joints between them. */
    public BodyDraft duplicate(Selection selection, double dx, double dy) {
        return copy(selection, false, dx, dy);
    }

    /**
     * The selected parts copied to the other side of the body, mirrored left to right about the
     * middle of the parts not selected (of the selection itself when everything is): a leg to the
     * other side. The joints between copies and those from a copy to a part not selected are
     * copied too, their limits mirrored; names ending in {@code l} or {@code r} after a dash swap
     * the letter ({@code thigh-rl} gives {@code thigh-rr}).
     */
    public BodyDraft mirror(Selection selection) {
        return copy(selection, true, 0, 0);
    }

    private BodyDraft copy(Selection selection, boolean mirrored, double dx, double dy) {
        if (selection.parts().isEmpty()) {
            return this;
        }
        double axis = mirrorAxis(selection);
        List<Part> more = new ArrayList<>(parts);
        Set<String> partNames = partNames();
        int[] copyOf = new int[parts.size()];
        Arrays.fill(copyOf, -1);
        for (int i : selection.parts()) {
            Part p = parts.get(i);
            String copyName = freeName(mirrored ? mirroredName(p.name()) : p.name(), partNames);
            partNames.add(copyName);
            Part copy = mirrored
                    ? new Part(copyName, p.widthPx(), p.heightPx(), clean(2 * axis - p.xPx()), p.yPx(),
                    mirroredAngle(p.angle()), p.density())
                    : new Part(copyName, p.widthPx(), p.heightPx(), clean(p.xPx() + dx), clean(p.yPx() + dy), p.angle(),
                    p.density());
            copyOf[i] = more.size();
            more.add(copy);
        }
        List<Joint> moreJoints = new ArrayList<>(joints);
        Set<String> jointNames = jointNames();
        for (Joint k : joints) {
            boolean aIn = copyOf[k.partA()] >= 0;
            boolean bIn = copyOf[k.partB()] >= 0;
            if (!(aIn && bIn || mirrored && (aIn || bIn))) {
                continue;
            }
            String copyName = freeName(mirrored ? mirroredName(k.name()) : k.name(), jointNames);
            jointNames.add(copyName);
            int a = aIn ? copyOf[k.partA()] : k.partA();
            int b = bIn ? copyOf[k.partB()] : k.partB();
            moreJoints.add(mirrored
                    ? new Joint(copyName, a, b, clean(2 * axis - k.xPx()), k.yPx(), k.drive(),
                    k.limits().map(l -> new AngleLimits(clean(-l.upper()), clean(-l.lower()))))
                    : new Joint(copyName, a, b, clean(k.xPx() + dx), clean(k.yPx() + dy), k.drive(), k.limits()));
        }
        return new BodyDraft(name, more, moreJoints, tracked, header);
    }

    /** The x about which {@link #mirror} reflects: the middle of the parts not selected, or of the selection's. */
    double mirrorAxis(Selection selection) {
        List<Part> around = new ArrayList<>();
        for (int i = 0; i < parts.size(); i++) {
            if (!selection.hasPart(i)) {
                around.add(parts.get(i));
            }
        }
        if (around.isEmpty()) {
            around = parts;
        }
        double left = Double.POSITIVE_INFINITY;
        double right = Double.NEGATIVE_INFINITY;
        for (Part p : around) {
            left = Math.min(left, p.xPx() - p.halfExtentX());
            right = Math.max(right, p.xPx() + p.halfExtentX());
        }
        return (left + right) / 2;
    }

    /** An angle mirrored left to right, kept in (−π, π]. */
    private static double mirroredAngle(double angle) {
        return angle == Math.PI ? Math.PI : clean(-angle);
    }

    private static String mirroredName(String name) {
        int dash = name.lastIndexOf('-');
        if (dash >= 0 && dash < name.length() - 1) {
            char last = name.charAt(name.length() - 1);
            if (last == 'l' || last == 'r') {
                return name.substring(0, name.length() - 1) + (last == 'l' ? 'r' : 'l');
            }
        }
        return name + "-m";
    }

    /**
     * {@code wanted} if no name in {@code taken} is it, else it with the first free number
     * after a dash ({@code p} gives {@code p0}, {@code p1}, ...: a bare prefix always takes a number).
     */
    static String freeName(String wanted, Set<String> taken) {
        boolean prefix = wanted.equals("p") || wanted.equals("j");
        if (!prefix && !taken.contains(wanted)) {
            return wanted;
        }
        String base = prefix ? wanted : wanted.replaceFirst("-\\d+$", "") + "-";
        for (int n = prefix ? 0 : 2; ; n++) {
            String candidate = base + n;
            if (!taken.contains(candidate)) {
                return candidate;
            }
        }
    }

    private Set<String> partNames() {
        Set<String> names = new HashSet<>();
        parts.forEach(p -> names.add(p.name()));
        return names;
    }

    private Set<String> jointNames() {
        Set<String> names = new HashSet<>();
        joints.forEach(k -> names.add(k.name()));
        return names;
    }

    /** No negative zero: it would be written "0" and read back as another number. */
    static double clean(double value) {
        return value + 0.0;
    }
}
