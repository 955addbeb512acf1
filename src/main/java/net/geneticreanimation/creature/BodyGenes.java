package net.geneticreanimation.creature;

import java.util.ArrayList;
import java.util.List;

/**
 * How a genome's body genes make a body from a starting one ({@code evolve-body=true}). The
 * genes are numbers in [−1, 1], as the brain's weights, so that the original's one-point
 * crossover and uniform mutation treat them alike. After the weights come, per part, two genes
 * (its width, then its height) and, per joint, one (where it sits along part A's side):
 *
 * <ul>
 * <li>a part's side is its starting side times 1 + {@link #SIZE_RANGE} · gene: from half to one
 * and a half times the start;</li>
 * <li>a joint's end on part A slides along the side of A it sits on by {@link #SLIDE_RANGE} ·
 * gene of that side's half length (a worm's joint moves up or down the segment's end), kept on
 * the side;</li>
 * <li>every gap keeps its starting vector (length and direction), every part its starting
 * angle, density and name; the body grows from part 0 outwards along the joints, then moves as
 * a whole so that its lowest point and its leftmost point are where the starting body's were.</li>
 * </ul>
 *
 * <p>A body that this gives may break a rule of {@link BodyDefinition} (two parts overlapping,
 * say). It is then repaired, never refused: the genes' effect is halved, again and again, until
 * the body is valid, and after {@link #REPAIRS} halvings the starting body itself is used. The
 * genome keeps its genes; the body is a function of them, so a genome always replays alike.
 * Immutable and thread-safe.
 *
 * @param start the starting body: the {@code body} setting
 */
public record BodyGenes(BodyDefinition start) {
    /** A part's side grows or shrinks by up to half its starting length. */
    public static final double SIZE_RANGE = 0.5;
    /** A joint slides along its side of part A by up to half that side's half length. */
    public static final double SLIDE_RANGE = 0.5;
    /** Halvings of the genes' effect before the starting body is used: 2⁻⁸ of the effect is below a pixel. */
    public static final int REPAIRS = 8;

    /** How many body genes a genome carries: two per part, one per joint. */
    public int count() {
        return 2 * start.partCount() + start.jointCount();
    }

    /** The body genes {@code genes[from..]} make: see the class comment. */
    public BodyDefinition express(double[] genes, int from) {
        if (genes.length - from != count()) {
            throw new IllegalArgumentException("the body needs " + count() + " genes, got " + (genes.length - from));
        }
        double effect = 1;
        for (int attempt = 0; attempt <= REPAIRS; attempt++) {
            BodyDefinition body = build(genes, from, effect);
            if (body != null) {
                return body;
            }
            effect /= 2;
        }
        return start;
    }

    /** The repaired effect the genes had on the body: 1 unrepaired, 0.5 after one halving, ..., 0 the start. */
    public double effect(double[] genes, int from) {
        double effect = 1;
        for (int attempt = 0; attempt <= REPAIRS; attempt++) {
            if (build(genes, from, effect) != null) {
                return effect;
            }
            effect /= 2;
        }
        return 0;
    }

    /** The body of the genes at {@code effect} (1: as they say), or null if it breaks a rule. */
    private BodyDefinition build(double[] genes, int from, double effect) {
        int parts = start.partCount();
        double[] width = new double[parts];
        double[] height = new double[parts];
        for (int i = 0; i < parts; i++) {
            BodyDefinition.Part part = start.part(i);
            width[i] = part.widthPx() * (1 + SIZE_RANGE * effect * genes[from + 2 * i]);
            height[i] = part.heightPx() * (1 + SIZE_RANGE * effect * genes[from + 2 * i + 1]);
        }
        double[] x = new double[parts];
        double[] y = new double[parts];
        boolean[] placed = new boolean[parts];
        x[0] = start.part(0).xPx();
        y[0] = start.part(0).yPx();
        placed[0] = true;
        double[] jointX = new double[start.jointCount()];
        double[] jointY = new double[start.jointCount()];
        // Grow outwards from part 0: a joint whose one part is placed places the other.
        for (int round = 0; round < start.jointCount(); round++) {
            for (int j = 0; j < start.jointCount(); j++) {
                BodyDefinition.Joint joint = start.joint(j);
                if (placed[joint.partA()] == placed[joint.partB()]) {
                    continue;
                }
                int parent = placed[joint.partA()] ? joint.partA() : joint.partB();
                int child = parent == joint.partA() ? joint.partB() : joint.partA();
                double slide = SLIDE_RANGE * effect * genes[from + 2 * parts + j];
                double[] parentEnd = end(parent, joint, width[parent], height[parent],
                        parent == joint.partA() ? slide : 0);
                double[] parentEndWorld = start.part(parent).outOfFrame(x[parent], y[parent], parentEnd[0], parentEnd[1]);
                double[] startParentEnd = start.part(parent).nearestPoint(joint.xPx(), joint.yPx());
                double[] startChildEnd = start.part(child).nearestPoint(joint.xPx(), joint.yPx());
                jointX[j] = parentEndWorld[0] + (joint.xPx() - startParentEnd[0]);
                jointY[j] = parentEndWorld[1] + (joint.yPx() - startParentEnd[1]);
                double childEndX = jointX[j] + (startChildEnd[0] - joint.xPx());
                double childEndY = jointY[j] + (startChildEnd[1] - joint.yPx());
                double[] childEnd = end(child, joint, width[child], height[child], child == joint.partA() ? slide : 0);
                double[] offset = start.part(child).outOfFrame(0, 0, childEnd[0], childEnd[1]);
                x[child] = childEndX - offset[0];
                y[child] = childEndY - offset[1];
                placed[child] = true;
            }
        }
        List<BodyDefinition.Part> grown = new ArrayList<>();
        for (int i = 0; i < parts; i++) {
            BodyDefinition.Part part = start.part(i);
            grown.add(new BodyDefinition.Part(part.name(), width[i], height[i], x[i], y[i], part.angle(), part.density()));
        }
        double dx = BodyDefinition.leftmostPx(start.parts()) - BodyDefinition.leftmostPx(grown);
        double dy = BodyDefinition.lowestPx(start.parts()) - BodyDefinition.lowestPx(grown);
        List<BodyDefinition.Part> moved = new ArrayList<>();
        for (BodyDefinition.Part part : grown) {
            moved.add(new BodyDefinition.Part(part.name(), part.widthPx(), part.heightPx(), part.xPx() + dx,
                    part.yPx() + dy, part.angle(), part.density()));
        }
        List<BodyDefinition.Joint> joints = new ArrayList<>();
        for (int j = 0; j < start.jointCount(); j++) {
            BodyDefinition.Joint joint = start.joint(j);
            joints.add(new BodyDefinition.Joint(joint.name(), joint.partA(), joint.partB(), jointX[j] + dx,
                    jointY[j] + dy, joint.drive(), joint.limits()));
        }
        if (BodyDefinition.problem(start.name(), moved, joints, start.tracked()).isPresent()) {
            return null;
        }
        return new BodyDefinition(start.name(), moved, joints, start.tracked());
    }

    /**
     * Part i's end of {@code joint} in its own frame for sides {@code w} x {@code h}: where the
     * starting end was, as a share of the half sides, slid along its side by {@code slide}.
     */
    private double[] end(int i, BodyDefinition.Joint joint, double w, double h, double slide) {
        BodyDefinition.Part part = start.part(i);
        double[] local = start.endInPart(i, joint);
        double u = local[0] / (part.widthPx() / 2);
        double v = local[1] / (part.heightPx() / 2);
        if (Math.abs(u) >= Math.abs(v)) {
            v = clamp(v + slide);
        } else {
            u = clamp(u + slide);
        }
        return new double[] {u * w / 2, v * h / 2};
    }

    private static double clamp(double share) {
        return Math.max(-1, Math.min(1, share));
    }
}
