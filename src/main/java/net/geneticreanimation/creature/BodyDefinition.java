package net.geneticreanimation.creature;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.regex.Pattern;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;

/**
 * What an animal's body is, as data: its parts (boxes), the joints between them and the part
 * whose travel is the fitness. Coordinates are the arena's pixels at the start (y grows
 * downwards; the ground's top is at y = 190 px, the wall's right face at x = −390 px); angles
 * are radians in the original's sense (from x towards y: clockwise on screen).
 *
 * <p>A joint sits at a point in the gap between its two parts, outside both: the drives join
 * the parts across that gap as they join a worm's segments (the rod from the point on one
 * part's outline nearest the joint's point to the nearest point on the other's; a revolute
 * joint at the point itself). The joints form a tree, so that the parts are one body and every
 * joint has one bend of its own. A part's +x end is its head end, the way bristles point.
 *
 * <p>The worm of {@code segments=N} is {@link #chain}{@code (N)}, built by the same code as any
 * other body. Immutable; the constructor refuses anything {@link #problem} finds.
 *
 * @param name    what the body is called, for captions and run files
 * @param parts   the parts, at least {@link #MIN_PARTS}, at most {@link #MAX_PARTS}
 * @param joints  the joints, parts − 1 of them, joining every part into one tree
 * @param tracked the index of the part whose x displacement is the fitness
 */
public record BodyDefinition(String name, List<Part> parts, List<Joint> joints, int tracked) {
    public static final int MIN_PARTS = 2;
    /**
     * Sixteen parts: with every input kind a brain then has 16 contact, 15 height and 15 angle
     * inputs, 50 nodes and 2,500 weights; what a life of such a body costs is in docs/bodies.md.
     */
    public static final int MAX_PARTS = 16;
    /** A part's side may be from 1 to 400 px: a body must fit in the window's view. */
    public static final double MIN_SIDE_PX = 1;
    public static final double MAX_SIDE_PX = 400;
    /** Density relative to the worm's segments (1: 1 kg per 20 x 10 px). */
    public static final double MIN_DENSITY = 0.01;
    public static final double MAX_DENSITY = 100;
    /** The gap a joint bridges, from the nearest point of one part to the nearest of the other, px. */
    public static final double MIN_GAP_PX = 2;
    public static final double MAX_GAP_PX = 20;
    /** The wall's right face and the ground's top, px: a body starts between them, above the ground. */
    public static final double WALL_FACE_X_PX = -390;
    public static final double GROUND_TOP_Y_PX = PixelScale.GROUND_TOP_PX;
    /**
     * How far right of the wall's face and how high above the ground a body may start, px: the
     * arena's start area. It leaves room for the largest body ({@link #MAX_PARTS} parts of
     * {@link #MAX_SIDE_PX} in a row, grown by half by body genes) and for a drop that lands below
     * the sane speed a life is checked against even under the strongest gravity; a body beyond it
     * would fall too fast, or start so far away, that every life were scored broken.
     */
    public static final double START_AREA_WIDTH_PX = 20_000;
    public static final double START_AREA_HEIGHT_PX = 10_000;
    private static final Pattern NAME = Pattern.compile("[A-Za-z][A-Za-z0-9_-]{0,39}");

    /*
     * The worm: the original's body, and the unit of every body's size and mass. Its segments are
     * the original's 20 x 10 px boxes of mass 1, segment i's centre starting at
     * x = SEGMENT_SPACING_PX · i + FIRST_SEGMENT_X_PX, y = WORM_Y_PX (10 px gaps, 20 px above the
     * ground), joint i between segments i and i+1 at the middle of their gap, the rightmost segment
     * (the front) tracked.
     */
    /** Fewer than two segments have no joint to move with. */
    public static final int MIN_SEGMENTS = 2;
    /**
     * Twelve segments at the original's spacing put the front one's centre at x = -30 px; see
     * docs/results.md for what was measured from 2 to 12.
     */
    public static final int MAX_SEGMENTS = 12;
    /** The worm's segment, and the unit of every part's density and mass: 20 x 10 px of 1 kg. */
    public static final double SEGMENT_WIDTH_PX = 20;
    public static final double SEGMENT_HEIGHT_PX = 10;
    public static final double SEGMENT_MASS_KG = 1;
    /** Distance between the worm's neighbouring centres: 10 px gaps between 20 px segments. */
    public static final double SEGMENT_SPACING_PX = 30;
    /** x of the worm's segment 0 at the start, px. */
    public static final double FIRST_SEGMENT_X_PX = -360;
    /** y of every segment of the worm at the start, px. */
    public static final double WORM_Y_PX = 170;

    /** The {@code segments} setting: the worm's length. */
    public static final Parameter SEGMENTS = Parameter.whole("segments", MIN_SEGMENTS, MAX_SEGMENTS, "5", "N",
            "Segments of the worm (body=worm), each 20 x 10 px, 30 px apart; the rightmost is the front, whose "
            + "travel is the fitness. The original's worm has 5.");

    /** The original's worm: five segments. */
    public static final BodyDefinition WORM = chain(SEGMENTS.defaultWhole());

    public BodyDefinition {
        Objects.requireNonNull(name, "name");
        parts = List.copyOf(parts);
        joints = List.copyOf(joints);
        Optional<Problem> problem = problem(name, parts, joints, tracked);
        if (problem.isPresent()) {
            throw new IllegalArgumentException(problem.get().message());
        }
    }

    /**
     * The worm of {@code segments} segments ({@link #MIN_SEGMENTS}..{@link #MAX_SEGMENTS}): 20 x 10 px
     * boxes of mass 1 in a row 20 px above the ground, 10 px apart, joined at the middle of each
     * gap, the front (rightmost) tracked. Named "worm".
     */
    public static BodyDefinition chain(int segments) {
        SEGMENTS.check(segments);
        List<Part> parts = new ArrayList<>();
        List<Joint> joints = new ArrayList<>();
        for (int i = 0; i < segments; i++) {
            parts.add(new Part("s" + i, SEGMENT_WIDTH_PX, SEGMENT_HEIGHT_PX, segmentXPx(i), WORM_Y_PX, 0, 1));
        }
        for (int i = 0; i + 1 < segments; i++) {
            joints.add(new Joint("j" + i, i, i + 1, (segmentXPx(i) + segmentXPx(i + 1)) / 2, WORM_Y_PX,
                    Optional.empty(), Optional.empty()));
        }
        return new BodyDefinition("worm", parts, joints, segments - 1);
    }

    /** x of the worm's segment i's centre at the start, px. */
    public static double segmentXPx(int i) {
        return SEGMENT_SPACING_PX * i + FIRST_SEGMENT_X_PX;
    }

    /** Whether this is the built-in worm of {@link #chain}: the {@code segments} setting applies to it. */
    public boolean isWorm() {
        return name.equals("worm") && parts.size() <= MAX_SEGMENTS && equals(chain(parts.size()));
    }

    /** What messages call one of these bodies: "worm" for the worm of any length, "animal" for any other. */
    public String singular() {
        return isWorm() ? "worm" : "animal";
    }

    /** What messages call several of these bodies: "worms" for the worm of any length, "animals" for any other. */
    public String plural() {
        return singular() + "s";
    }

    /** What messages call animals of {@code bodies} together: "worms" if every one is the worm, else "animals". */
    public static String plural(java.util.Collection<BodyDefinition> bodies) {
        return bodies.stream().allMatch(BodyDefinition::isWorm) ? WORM.plural() : "animals";
    }

    /** This body under another name. */
    public BodyDefinition named(String newName) {
        return new BodyDefinition(newName, parts, joints, tracked);
    }

    /**
     * This body with every joint driven by {@code kind}, whatever drive it names: so that a
     * sweep can try every drive on a body whose joints name their own. Angle limits are kept
     * where {@code kind} has them and dropped where it has none.
     */
    public BodyDefinition withEveryDrive(JointKind kind) {
        List<Joint> driven = new ArrayList<>();
        for (Joint joint : joints) {
            driven.add(new Joint(joint.name(), joint.partA(), joint.partB(), joint.xPx(), joint.yPx(),
                    Optional.of(kind), kind.hasLimits() ? joint.limits() : Optional.empty()));
        }
        return new BodyDefinition(name, parts, driven, tracked);
    }

    public int partCount() {
        return parts.size();
    }

    public int jointCount() {
        return joints.size();
    }

    public Part part(int i) {
        return parts.get(i);
    }

    public Joint joint(int j) {
        return joints.get(j);
    }

    /** The index of the part called {@code partName}, or −1. */
    public int partIndex(String partName) {
        for (int i = 0; i < parts.size(); i++) {
            if (parts.get(i).name().equals(partName)) {
                return i;
            }
        }
        return -1;
    }

    /** The brain outputs joint j takes with the run's {@code runJoint}: its own drive's, or the run's. */
    public JointKind driveOf(int j, JointKind runJoint) {
        return joints.get(j).drive().orElse(runJoint);
    }

    /** Brain outputs of the whole body with the run's {@code runJoint}: every joint's drive's outputs. */
    public int outputs(JointKind runJoint) {
        int outputs = 0;
        for (int j = 0; j < joints.size(); j++) {
            outputs += driveOf(j, runJoint).outputsPerGap();
        }
        return outputs;
    }

    /** The part the heading is measured from: the first part, or (when that is the tracked one) none. */
    public int headingRear() {
        return tracked == 0 ? -1 : 0;
    }

    /**
     * The length of joint j's gap in {@code pose}, px: the distance between the two ends it
     * bridges, each where it was at the start in its own part's frame (a worm's: 10 px lying
     * straight).
     */
    public double gapLengthPx(int j, SensedBody pose) {
        Joint joint = joints.get(j);
        double[] a = endInWorld(joint.partA(), joint, pose);
        double[] b = endInWorld(joint.partB(), joint, pose);
        double dx = b[0] - a[0];
        double dy = b[1] - a[1];
        return Math.sqrt(dx * dx + dy * dy);
    }

    /** Part i's end of {@code joint} in its own frame, px: the point of it nearest the joint's point, at the start. */
    public double[] endInPart(int i, Joint joint) {
        Part part = parts.get(i);
        double[] end = part.nearestPoint(joint.xPx(), joint.yPx());
        return part.intoFrame(end[0] - part.xPx(), end[1] - part.yPx());
    }

    private double[] endInWorld(int i, Joint joint, SensedBody pose) {
        double[] local = endInPart(i, joint);
        double angle = pose.angle(i);
        double c = StrictMath.cos(angle);
        double s = StrictMath.sin(angle);
        return new double[] {pose.xPx(i) + (c * local[0] - s * local[1]), pose.yPx(i) + (s * local[0] + c * local[1])};
    }

    /** The smallest x any part reaches at the start, px. */
    public double leftmostPx() {
        return leftmostPx(parts);
    }

    /** The smallest x any of {@code parts} reaches, px. */
    public static double leftmostPx(List<Part> parts) {
        double left = Double.POSITIVE_INFINITY;
        for (Part part : parts) {
            left = Math.min(left, part.xPx() - part.halfExtentX());
        }
        return left;
    }

    /** The largest y (the lowest point, y down) any of {@code parts} reaches, px. */
    public static double lowestPx(List<Part> parts) {
        double low = Double.NEGATIVE_INFINITY;
        for (Part part : parts) {
            low = Math.max(low, part.yPx() + part.halfExtentY());
        }
        return low;
    }

    /** The body's length along x at the start, px: from its leftmost to its rightmost point. */
    public double lengthPx() {
        double right = Double.NEGATIVE_INFINITY;
        for (Part part : parts) {
            right = Math.max(right, part.xPx() + part.halfExtentX());
        }
        return right - leftmostPx();
    }

    /** The total mass, in the worm's segments (a segment is 1). */
    public double mass() {
        double mass = 0;
        for (Part part : parts) {
            mass += part.mass();
        }
        return mass;
    }

    /**
     * One box of a body.
     *
     * @param name     its name, unique in the body
     * @param widthPx  its length along its own x axis, px
     * @param heightPx its thickness, px
     * @param xPx      its centre's x at the start, px
     * @param yPx      its centre's y at the start, px (downwards)
     * @param angle    its rotation at the start, radians, in (−π, π]
     * @param density  its density relative to the worm's segments
     */
    public record Part(String name, double widthPx, double heightPx, double xPx, double yPx, double angle,
                       double density) {
        public Part {
            Objects.requireNonNull(name, "name");
        }

        /** How far its corners reach above and below its centre when it is turned by {@code turnedBy} (radians), px. */
        public double verticalHalfExtentPx(double turnedBy) {
            return widthPx / 2 * Math.abs(Math.sin(turnedBy)) + heightPx / 2 * Math.abs(Math.cos(turnedBy));
        }

        /** Its corners at the start, px, counter-clockwise in its own frame: x0, y0, x1, y1, ... */
        public double[] corners() {
            double hw = widthPx / 2;
            double hh = heightPx / 2;
            double[] signs = {-1, -1, 1, -1, 1, 1, -1, 1};
            double[] corners = new double[8];
            for (int k = 0; k < 4; k++) {
                double[] corner = outOfFrame(xPx, yPx, signs[2 * k] * hw, signs[2 * k + 1] * hh);
                corners[2 * k] = corner[0];
                corners[2 * k + 1] = corner[1];
            }
            return corners;
        }

        /**
         * A world offset (dx, dy), px, in this part's own frame at the start: turned back by its
         * angle, and for an unrotated part left as it is, so that a worm's numbers keep their bits.
         */
        public double[] intoFrame(double dx, double dy) {
            if (angle == 0) {
                return new double[] {dx, dy};
            }
            double c = StrictMath.cos(angle);
            double s = StrictMath.sin(angle);
            return new double[] {c * dx + s * dy, -s * dx + c * dy};
        }

        /** The world point, px, of (lx, ly) in this part's own frame at its start angle, with its centre at (cx, cy). */
        public double[] outOfFrame(double cx, double cy, double lx, double ly) {
            double c = StrictMath.cos(angle);
            double s = StrictMath.sin(angle);
            return new double[] {cx + c * lx - s * ly, cy + s * lx + c * ly};
        }

        /** Its mass in the worm's segments (a 20 x 10 px segment of density 1 is 1). */
        public double mass() {
            return density * widthPx * heightPx / (SEGMENT_WIDTH_PX * SEGMENT_HEIGHT_PX);
        }

        /** Half its extent along x at the start, px. */
        public double halfExtentX() {
            return widthPx / 2 * Math.abs(StrictMath.cos(angle)) + heightPx / 2 * Math.abs(StrictMath.sin(angle));
        }

        /** Half its extent along y at the start, px. */
        public double halfExtentY() {
            return widthPx / 2 * Math.abs(StrictMath.sin(angle)) + heightPx / 2 * Math.abs(StrictMath.cos(angle));
        }

        /**
         * The point of this part (its outline or inside) nearest to (x, y), px: the point
         * clamped into the box in the part's own frame. For an unrotated part this is plain
         * clamping, so the worm's gap ends keep their bits.
         */
        public double[] nearestPoint(double x, double y) {
            if (angle == 0) {
                return new double[] {clamp(x, xPx - widthPx / 2, xPx + widthPx / 2),
                        clamp(y, yPx - heightPx / 2, yPx + heightPx / 2)};
            }
            double[] local = intoFrame(x - xPx, y - yPx);
            return outOfFrame(xPx, yPx, clamp(local[0], -widthPx / 2, widthPx / 2),
                    clamp(local[1], -heightPx / 2, heightPx / 2));
        }

        /** How far (x, y) is from this part, px: 0 on or inside it. */
        public double distanceTo(double x, double y) {
            double[] nearest = nearestPoint(x, y);
            return Math.hypot(x - nearest[0], y - nearest[1]);
        }

        private static double clamp(double v, double lo, double hi) {
            return Math.max(lo, Math.min(hi, v));
        }
    }

    /**
     * A joint between two parts.
     *
     * @param name   its name, unique in the body
     * @param partA  the index of the part it turns relative to (a worm's rear segment)
     * @param partB  the index of the other part
     * @param xPx    its point, px, in the gap between the two parts
     * @param yPx    its point's y, px
     * @param drive  its own drive, or empty for the run's {@code joint} setting
     * @param limits its angle limits, for a drive that has them
     */
    public record Joint(String name, int partA, int partB, double xPx, double yPx, Optional<JointKind> drive,
                        Optional<AngleLimits> limits) {
        public Joint {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(drive, "drive");
            Objects.requireNonNull(limits, "limits");
        }
    }

    /**
     * How far a joint may bend: the angle of part B relative to part A, radians in the
     * original's sense, each in (−π, π], lower < upper, the start (0) between them.
     */
    public record AngleLimits(double lower, double upper) {
    }

    /** What is wrong with a body: which element (a part, a joint or the tracked line) and why. */
    public record Problem(Element element, int index, String message) {
        /** The kinds of line a body file has. */
        public enum Element { PART, JOINT, TRACK, BODY }
    }

    /** The first thing that makes these parts and joints no body, if any. */
    public static Optional<Problem> problem(String name, List<Part> parts, List<Joint> joints, int tracked) {
        if (parts.size() < MIN_PARTS) {
            return body("a body needs at least " + MIN_PARTS + " parts, has " + parts.size());
        }
        if (parts.size() > MAX_PARTS) {
            return Optional.of(new Problem(Problem.Element.PART, MAX_PARTS, "a body has at most " + MAX_PARTS
                    + " parts (a larger brain and body than this program is measured for); this is part "
                    + (MAX_PARTS + 1)));
        }
        for (int i = 0; i < parts.size(); i++) {
            Optional<Problem> problem = partProblem(parts, i);
            if (problem.isPresent()) {
                return problem;
            }
        }
        for (int j = 0; j < joints.size(); j++) {
            Optional<Problem> problem = jointProblem(parts, joints, j);
            if (problem.isPresent()) {
                return problem;
            }
        }
        Optional<Problem> tree = treeProblem(parts, joints);
        if (tree.isPresent()) {
            return tree;
        }
        if (tracked < 0 || tracked >= parts.size()) {
            return Optional.of(new Problem(Problem.Element.TRACK, 0, "the tracked part must be one of the parts"));
        }
        return Optional.empty();
    }

    private static Optional<Problem> body(String message) {
        return Optional.of(new Problem(Problem.Element.BODY, 0, message));
    }

    private static Optional<Problem> partProblem(List<Part> parts, int i) {
        Part part = parts.get(i);
        String what = "part " + part.name();
        if (!NAME.matcher(part.name()).matches()) {
            return partError(i, "'" + part.name() + "' is no name: a letter, then up to 39 letters, digits, - or _");
        }
        for (int k = 0; k < i; k++) {
            if (parts.get(k).name().equals(part.name())) {
                return partError(i, "a second part called " + part.name());
            }
        }
        if (!(part.widthPx() >= MIN_SIDE_PX && part.widthPx() <= MAX_SIDE_PX)
                || !(part.heightPx() >= MIN_SIDE_PX && part.heightPx() <= MAX_SIDE_PX)) {
            return partError(i, what + ": width and height must be in " + num(MIN_SIDE_PX) + ".." + num(MAX_SIDE_PX)
                    + " px, were " + num(part.widthPx()) + " and " + num(part.heightPx()));
        }
        if (!Double.isFinite(part.xPx()) || !Double.isFinite(part.yPx())) {
            return partError(i, what + ": its position must be finite");
        }
        if (!(part.angle() > -Math.PI && part.angle() <= Math.PI)) {
            return partError(i, what + ": angle must be in (-pi, pi] radians, was " + num(part.angle()));
        }
        if (!(part.density() >= MIN_DENSITY && part.density() <= MAX_DENSITY)) {
            return partError(i, what + ": density must be in " + num(MIN_DENSITY) + ".." + num(MAX_DENSITY)
                    + " (the worm's segments: 1), was " + num(part.density()));
        }
        if (part.yPx() + part.halfExtentY() > GROUND_TOP_Y_PX) {
            return partError(i, what + " reaches below the ground's top at y = " + num(GROUND_TOP_Y_PX) + " px");
        }
        if (part.xPx() - part.halfExtentX() < WALL_FACE_X_PX) {
            return partError(i, what + " reaches into the wall, whose right face is at x = " + num(WALL_FACE_X_PX)
                    + " px");
        }
        if (part.xPx() + part.halfExtentX() > WALL_FACE_X_PX + START_AREA_WIDTH_PX
                || part.yPx() - part.halfExtentY() < GROUND_TOP_Y_PX - START_AREA_HEIGHT_PX) {
            return partError(i, what + " at x = " + num(part.xPx()) + ", y = " + num(part.yPx()) + " px lies outside"
                    + " the arena's start area: every part must lie within x = " + num(WALL_FACE_X_PX) + ".."
                    + num(WALL_FACE_X_PX + START_AREA_WIDTH_PX) + " px (the wall's face and right of it) and y = "
                    + num(GROUND_TOP_Y_PX - START_AREA_HEIGHT_PX) + ".." + num(GROUND_TOP_Y_PX)
                    + " px (above the ground's top)");
        }
        for (int k = 0; k < i; k++) {
            if (overlap(parts.get(k), part)) {
                return partError(i, what + " overlaps part " + parts.get(k).name() + " at rest");
            }
        }
        return Optional.empty();
    }

    private static Optional<Problem> partError(int i, String message) {
        return Optional.of(new Problem(Problem.Element.PART, i, message));
    }

    private static Optional<Problem> jointProblem(List<Part> parts, List<Joint> joints, int j) {
        Joint joint = joints.get(j);
        String what = "joint " + joint.name();
        if (!NAME.matcher(joint.name()).matches()) {
            return jointError(j, "'" + joint.name() + "' is no name: a letter, then up to 39 letters, digits, - or _");
        }
        for (int k = 0; k < j; k++) {
            if (joints.get(k).name().equals(joint.name())) {
                return jointError(j, "a second joint called " + joint.name());
            }
        }
        if (joint.partA() < 0 || joint.partA() >= parts.size() || joint.partB() < 0 || joint.partB() >= parts.size()) {
            return jointError(j, what + " joins a part that does not exist");
        }
        if (joint.partA() == joint.partB()) {
            return jointError(j, what + " joins part " + parts.get(joint.partA()).name() + " to itself");
        }
        for (int k = 0; k < j; k++) {
            Joint other = joints.get(k);
            if (Math.min(other.partA(), other.partB()) == Math.min(joint.partA(), joint.partB())
                    && Math.max(other.partA(), other.partB()) == Math.max(joint.partA(), joint.partB())) {
                return jointError(j, what + " joins the same two parts as joint " + other.name());
            }
        }
        if (!Double.isFinite(joint.xPx()) || !Double.isFinite(joint.yPx())) {
            return jointError(j, what + ": its point must be finite");
        }
        Part a = parts.get(joint.partA());
        Part b = parts.get(joint.partB());
        for (Part part : List.of(a, b)) {
            if (!(part.distanceTo(joint.xPx(), joint.yPx()) >= MIN_GAP_PX / 2)) {
                return jointError(j, what + ": its point (" + num(joint.xPx()) + ", " + num(joint.yPx())
                        + ") must lie in the gap between " + a.name() + " and " + b.name() + ", at least "
                        + num(MIN_GAP_PX / 2) + " px outside both; it is " + num(part.distanceTo(joint.xPx(),
                        joint.yPx())) + " px from " + part.name());
            }
        }
        double[] endA = a.nearestPoint(joint.xPx(), joint.yPx());
        double[] endB = b.nearestPoint(joint.xPx(), joint.yPx());
        double gap = Math.hypot(endB[0] - endA[0], endB[1] - endA[1]);
        if (!(gap <= MAX_GAP_PX)) {
            return jointError(j, what + ": the gap it bridges, " + num(gap) + " px from " + a.name() + " to "
                    + b.name() + ", must be at most " + num(MAX_GAP_PX) + " px");
        }
        if (joint.limits().isPresent()) {
            AngleLimits limits = joint.limits().get();
            for (double limit : new double[] {limits.lower(), limits.upper()}) {
                if (!(limit > -Math.PI && limit <= Math.PI)) {
                    return jointError(j, what + ": angle limits must be in (-pi, pi] radians, was " + num(limit));
                }
            }
            if (!(limits.lower() < limits.upper())) {
                return jointError(j, what + ": the lower angle limit must be below the upper");
            }
            if (!(limits.lower() <= 0 && limits.upper() >= 0)) {
                return jointError(j, what + ": the angle limits must hold the start, 0");
            }
            JointKind drive = joint.drive().orElse(null);
            if (drive == null || !drive.hasLimits()) {
                return jointError(j, what + ": angle limits need a drive that has them on the same line ("
                        + Keyed.keys(JointKind.withLimits()) + ")");
            }
        }
        return Optional.empty();
    }

    private static Optional<Problem> jointError(int j, String message) {
        return Optional.of(new Problem(Problem.Element.JOINT, j, message));
    }

    /** The joints must join every part, with no loop: a tree of parts − 1 joints. */
    private static Optional<Problem> treeProblem(List<Part> parts, List<Joint> joints) {
        int[] group = new int[parts.size()];
        for (int i = 0; i < group.length; i++) {
            group[i] = i;
        }
        for (int j = 0; j < joints.size(); j++) {
            Joint joint = joints.get(j);
            int a = root(group, joint.partA());
            int b = root(group, joint.partB());
            if (a == b) {
                return jointError(j, "joint " + joint.name() + " closes a loop: " + parts.get(joint.partA()).name()
                        + " and " + parts.get(joint.partB()).name() + " are already joined (the joints must form a tree)");
            }
            group[Math.max(a, b)] = Math.min(a, b);
        }
        for (int i = 1; i < parts.size(); i++) {
            if (root(group, i) != root(group, 0)) {
                return partError(i, "part " + parts.get(i).name() + " is not joined to part " + parts.get(0).name()
                        + ": the parts must be one body");
            }
        }
        return Optional.empty();
    }

    private static int root(int[] group, int i) {
        while (group[i] != i) {
            i = group[i];
        }
        return i;
    }

    /** Whether two parts overlap (more than touch), by the separating axis test on their outlines. */
    static boolean overlap(Part a, Part b) {
        double[] ca = a.corners();
        double[] cb = b.corners();
        for (double[] axis : axes(a, b)) {
            double[] pa = project(ca, axis);
            double[] pb = project(cb, axis);
            double tolerance = 1e-9 * (1 + Math.abs(pa[1]) + Math.abs(pb[1]));
            if (pa[1] <= pb[0] + tolerance || pb[1] <= pa[0] + tolerance) {
                return false;
            }
        }
        return true;
    }

    private static double[][] axes(Part a, Part b) {
        return new double[][] {
            {StrictMath.cos(a.angle()), StrictMath.sin(a.angle())}, {-StrictMath.sin(a.angle()), StrictMath.cos(a.angle())},
            {StrictMath.cos(b.angle()), StrictMath.sin(b.angle())}, {-StrictMath.sin(b.angle()), StrictMath.cos(b.angle())}};
    }

    private static double[] project(double[] corners, double[] axis) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < 4; k++) {
            double p = corners[2 * k] * axis[0] + corners[2 * k + 1] * axis[1];
            lo = Math.min(lo, p);
            hi = Math.max(hi, p);
        }
        return new double[] {lo, hi};
    }

    static String num(double value) {
        return value == Math.rint(value) && Math.abs(value) < 1e15 ? Long.toString((long) value) : Double.toString(value);
    }
}
