package net.geneticreanimation.render;

import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;

/**
 * What {@link WorldPainter} needs of a body, worked out once from its {@link BodyDefinition}:
 * each part's size, and where each joint's pieces sit in the frames of the two parts it joins,
 * as they were at the start (the points move with their parts, as the simulation's anchors do).
 * Per joint: the ends of its gap ({@link BodyDefinition#endInPart}), its point as each part
 * carries it, and the anchors of its two muscles, {@link BodyDefinition#SEGMENT_HEIGHT_PX} / 2 to each
 * side of the gap's axis at each end, where {@code creature.Muscle} fixes them. For the worm
 * these are the numbers the painter always used (a segment's end 10 px ahead of its centre, the
 * joint 15 px), so its pictures keep their pixels. Immutable.
 */
final class BodyDrawing {
    /** Offsets in a part's own frame, px (x along its axis, y across it, towards its bottom edge). */
    private final double[] endA;
    private final double[] endB;
    private final double[] pointInA;
    private final double[] pointInB;
    /** The top muscle's anchors (side −1), then the bottom one's (side +1): x, y in A's frame, then in B's. */
    private final double[] musclesA;
    private final double[] musclesB;
    private final BodyDefinition body;
    private final boolean worm;

    private BodyDrawing(BodyDefinition body) {
        this.body = body;
        this.worm = body.isWorm();
        int joints = body.jointCount();
        endA = new double[2 * joints];
        endB = new double[2 * joints];
        pointInA = new double[2 * joints];
        pointInB = new double[2 * joints];
        musclesA = new double[4 * joints];
        musclesB = new double[4 * joints];
        for (int j = 0; j < joints; j++) {
            BodyDefinition.Joint joint = body.joint(j);
            BodyDefinition.Part a = body.part(joint.partA());
            BodyDefinition.Part b = body.part(joint.partB());
            double[] ea = body.endInPart(joint.partA(), joint);
            double[] eb = body.endInPart(joint.partB(), joint);
            put(endA, j, ea);
            put(endB, j, eb);
            put(pointInA, j, inFrame(a, joint.xPx(), joint.yPx()));
            put(pointInB, j, inFrame(b, joint.xPx(), joint.yPx()));
            // The gap's axis at the start, from A's end to B's end, and the muscles' offset across it.
            double[] worldA = a.nearestPoint(joint.xPx(), joint.yPx());
            double[] worldB = b.nearestPoint(joint.xPx(), joint.yPx());
            double dx = worldB[0] - worldA[0];
            double dy = worldB[1] - worldA[1];
            double length = Math.sqrt(dx * dx + dy * dy);
            double[] across = {-dy / length, dx / length};
            double[] acrossInA = a.intoFrame(across[0], across[1]);
            double[] acrossInB = b.intoFrame(across[0], across[1]);
            double half = BodyDefinition.SEGMENT_HEIGHT_PX / 2;
            for (int side = 0; side < 2; side++) {
                double s = side == 0 ? -half : half;
                musclesA[4 * j + 2 * side] = ea[0] + s * acrossInA[0];
                musclesA[4 * j + 2 * side + 1] = ea[1] + s * acrossInA[1];
                musclesB[4 * j + 2 * side] = eb[0] + s * acrossInB[0];
                musclesB[4 * j + 2 * side + 1] = eb[1] + s * acrossInB[1];
            }
        }
    }

    /**
     * The last drawing made, for the body it was made of: a replay's frames all share their
     * track's body, so a window drawing 60 frames a second works each body out once (telling a
     * worm from another body builds a worm to compare). Immutable, so sharing it across
     * threads is safe.
     */
    private static volatile BodyDrawing last;

    /** The drawing of {@code body}. */
    static BodyDrawing of(BodyDefinition body) {
        BodyDrawing drawing = last;
        if (drawing == null || drawing.body != body) {
            drawing = new BodyDrawing(body);
            last = drawing;
        }
        return drawing;
    }

    private static void put(double[] into, int j, double[] xy) {
        into[2 * j] = xy[0];
        into[2 * j + 1] = xy[1];
    }

    /** The point (x, y) in {@code part}'s own frame at the start, px. */
    private static double[] inFrame(BodyDefinition.Part part, double x, double y) {
        return part.intoFrame(x - part.xPx(), y - part.yPx());
    }

    BodyDefinition body() {
        return body;
    }

    /** Whether this is the built-in worm: its pictures are the original's, with no part marked. */
    boolean worm() {
        return worm;
    }

    int joints() {
        return body.jointCount();
    }

    int partA(int j) {
        return body.joint(j).partA();
    }

    int partB(int j) {
        return body.joint(j).partB();
    }

    double width(int i) {
        return body.part(i).widthPx();
    }

    double height(int i) {
        return body.part(i).heightPx();
    }

    /** How far part i of {@code pose} reaches above its centre now, px: a worm's segment 5 px lying flat, 11.2 at most. */
    double aboveCentre(Pose pose, int i) {
        return body.part(i).verticalHalfExtentPx(pose.angle(i));
    }

    /** The world point, px, of part i of {@code pose} at ({@code alongPx}, {@code acrossPx}) in its own frame. */
    static double[] pointOn(Pose pose, int i, double alongPx, double acrossPx) {
        double cos = Math.cos(pose.angle(i));
        double sin = Math.sin(pose.angle(i));
        return new double[] {pose.x(i) + cos * alongPx - sin * acrossPx, pose.y(i) + sin * alongPx + cos * acrossPx};
    }

    /** Joint j's end on part A in {@code pose}, world px. */
    double[] endA(Pose pose, int j) {
        return pointOn(pose, partA(j), endA[2 * j], endA[2 * j + 1]);
    }

    /** Joint j's end on part B in {@code pose}, world px. */
    double[] endB(Pose pose, int j) {
        return pointOn(pose, partB(j), endB[2 * j], endB[2 * j + 1]);
    }

    /**
     * Where joint j is drawn in {@code pose}, world px: the middle of its point as part A
     * carries it and as part B does (they coincide up to the solver's slack, or the muscles'
     * give).
     */
    double[] point(Pose pose, int j) {
        int a = partA(j);
        int b = partB(j);
        double cosA = Math.cos(pose.angle(a));
        double sinA = Math.sin(pose.angle(a));
        double cosB = Math.cos(pose.angle(b));
        double sinB = Math.sin(pose.angle(b));
        double ax = pointInA[2 * j];
        double ay = pointInA[2 * j + 1];
        double bx = pointInB[2 * j];
        double by = pointInB[2 * j + 1];
        // Summed left to right as the worm's pins always were: its pixels stay as they were.
        return new double[] {(pose.x(a) + (cosA * ax - sinA * ay) + pose.x(b) + (cosB * bx - sinB * by)) / 2,
                (pose.y(a) + (sinA * ax + cosA * ay) + pose.y(b) + (sinB * bx + cosB * by)) / 2};
    }

    /** Joint j's top ({@code side} −1) or bottom (+1) muscle in {@code pose}: its anchor on A, then on B, world px. */
    double[][] muscle(Pose pose, int j, int side) {
        int k = 4 * j + (side < 0 ? 0 : 2);
        return new double[][] {pointOn(pose, partA(j), musclesA[k], musclesA[k + 1]),
            pointOn(pose, partB(j), musclesB[k], musclesB[k + 1])};
    }
}
