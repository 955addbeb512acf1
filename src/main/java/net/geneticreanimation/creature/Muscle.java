package net.geneticreanimation.creature;

import java.util.List;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.RopeJointDef;
import org.jbox2d.dynamics.joints.WheelJointDef;

/**
 * {@code joint=muscle}: each gap is bridged by two muscles, one from corner to corner along the
 * top edge of the two parts and one along the bottom edge, each driven by its own brain
 * output. A muscle is a spring-damper towards a rest length its output sets, its force (pull or
 * push) capped at {@code maxForce}:
 *
 * <pre>
 * F = clamp(STIFFNESS · (L − rest) + DAMPING · dL/dt, −maxForce, maxForce)   (positive pulls the ends together)
 * </pre>
 *
 * applied at the two anchors along the muscle, equal and opposite, once per step before the
 * solver. Contracting one muscle bends the gap (the top one: part B turns
 * counter-clockwise in jbox2d, its front end up), contracting both shortens it, relaxing both
 * lengthens it. A spring towards a rest length rather than a force the brain sets, because a
 * force alone makes the gap's length the integral of what the brain says: it drifts to a limit
 * and stays there unless the brain balances it step by step, where a rest length gives every
 * output a shape to hold, as the other joints' rest angles do. It pushes as well as pulls: it
 * stands for the muscle together with the body fluid an earthworm's segment pushes against.
 *
 * <p>What keeps the parts together: a wheel joint (jbox2d's line joint, with its spring and
 * motor off) lets part B's point at the gap's middle slide along part A's
 * axis and turn freely about it, so a gap can bend and change its length but not shear; two rope
 * joints along part A's axis hold that point between {@link #MIN_SLIDE_PX} and
 * {@link #ROPE_LENGTH_PX} from part A's end less half a segment (a worm's: its centre), so the gap is at most
 * {@link #MAX_LENGTH_PX}; and the two parts collide, so that they never pass through each other.
 *
 * <p>The brain's output node n ∈ [−1, 1] asks for the rest length
 * {@code MAX − (n + 1) / 2 · (MAX − MIN)}: −1 relaxed ({@link #MAX_LENGTH_PX}), 0 the starting
 * gap of 10 px, +1 fully contracted ({@link #MIN_LENGTH_PX}); the rest length moves towards it
 * at most {@link #MAX_REST_LENGTH_STEP_PX} per step, so that the whole range takes 20 steps, as
 * the whole range of the other joints' rest angles does. Immutable.
 *
 * @param maxForce the force cap of one muscle, in the original's units kg·px/s²
 */
public record Muscle(double maxForce) implements JointDrive {
    /**
     * The {@code muscle-strength} setting: {@link #maxForce} before the joint strength. Its
     * largest value, a hundred times a worm segment's weight in the original's gravity, is more than
     * the strongest push the muscle's fixed spring gives over its whole range (25 kg/s² × 16 px =
     * 400): above it the cap changes nothing but the damping (docs/reliability.md).
     */
    public static final DriveParameter STRENGTH = new DriveParameter("muscle-strength", 0.01, 1000,
            "78.53981633974483", "FORCE", "joint=muscle only: the largest force of one muscle, pulling or pushing, "
            + "in kg px/s^2, times joint-strength: the servo's torque cap over the 10 px between the two muscles "
            + "of a gap, so that bending pushes as hard as the original spring at its largest.", true, false);
    /** What the muscles take from the settings. */
    public static final List<DriveParameter> PARAMETERS = List.of(STRENGTH);
    /** The shortest rest length, px: fully contracted. */
    public static final double MIN_LENGTH_PX = 2;
    /** The longest rest length, px, and the longest gap the rope allows: relaxed. */
    public static final double MAX_LENGTH_PX = 18;
    /** The rest length of a muscle at the start: the worm's 10 px gaps. */
    public static final double START_LENGTH_PX = BodyDefinition.SEGMENT_SPACING_PX - BodyDefinition.SEGMENT_WIDTH_PX;
    /** How far the rest length moves per step at most, px: the range in 20 steps. */
    public static final double MAX_REST_LENGTH_STEP_PX = (MAX_LENGTH_PX - MIN_LENGTH_PX) / 20;
    private static final Effector REST_LENGTH_EFFECTOR = new Effector(MAX_REST_LENGTH_STEP_PX);
    /**
     * Spring constant of one muscle, kg/s² (the same in metres and pixels). With the two muscles
     * of a gap between two 1 kg parts, a worm's (reduced mass 0.5 kg) it gives 10 rad/s, 1.6 Hz; with
     * {@link #DAMPING} the gap is critically damped. Far below the explicit limit 2 / dt at the
     * longest step allowed (30 rad/s at 1/15 s).
     */
    public static final double STIFFNESS = 25;
    /**
     * The rope's length, px: from part A's anchor (a worm's: its centre) to part B's point at the
     * gap's middle, which the wheel joint keeps on part A's axis. Lying straight that
     * point is half a segment plus half the gap from the centre, so the gap is
     * {@link #MAX_LENGTH_PX} at the rope's full length, and less when bent. Not from face to
     * face: jbox2d 2.2.1.1's rope joint leaks two of its world's pooled rotations in every step
     * its ends are closer than its linear slop, and a world runs out of them after 50 such steps;
     * these ends stay at least {@link #MIN_SLIDE_PX} apart.
     */
    static final double ROPE_LENGTH_PX = MAX_LENGTH_PX + BodyDefinition.SEGMENT_WIDTH_PX / 2 - START_LENGTH_PX / 2;
    /**
     * The least distance of that point from part A's anchor, px: lying straight, the
     * facing ends touch. Without it part B, bent a right angle, could slide back
     * along the axis over the top of part A. A second rope, from a point {@link #AHEAD_PX}
     * ahead of part A's anchor, keeps it, since a rope can only hold a distance down.
     */
    static final double MIN_SLIDE_PX = BodyDefinition.SEGMENT_WIDTH_PX / 2 - START_LENGTH_PX / 2;
    /** Where the second rope starts, px ahead of part A's anchor: 10 px beyond the farthest slide. */
    static final double AHEAD_PX = ROPE_LENGTH_PX + 10;
    /** Damping of one muscle, kg/s: critical for the gap's length mode (2 · 0.5 kg · 10 rad/s over two muscles). */
    public static final double DAMPING = 5;

    public Muscle {
        if (!(maxForce > 0.0) || !Double.isFinite(maxForce)) {
            throw new IllegalArgumentException("muscle force must be positive and finite, was " + maxForce);
        }
    }

    /** The muscles of {@code settings}, their force cap times {@code strength}. */
    static Muscle of(DriveSettings settings, double strength, double timeStep) {
        return new Muscle(settings.get(STRENGTH) * strength);
    }

    @Override
    public int outputsPerGap() {
        return JointKind.MUSCLE.outputsPerGap();
    }

    @Override
    public double initialCommand() {
        return START_LENGTH_PX;
    }

    /** The rest length, px, that node value {@code node} asks for: see the class comment. */
    @Override
    public double target(double node) {
        return MAX_LENGTH_PX - (node + 1) / 2 * (MAX_LENGTH_PX - MIN_LENGTH_PX);
    }

    @Override
    public double nextCommand(double restLength, double target) {
        return REST_LENGTH_EFFECTOR.next(restLength, target);
    }

    @Override
    public DrivenJoint join(World world, Body partA, Body partB, Gap gap, PixelScale scale) {
        WheelJointDef line = new WheelJointDef();
        line.initialize(partA, partB, gap.middle(), gap.axis());
        line.enableMotor = false;
        line.frequencyHz = 0f;
        line.dampingRatio = 0f;
        // jbox2d lets two bodies collide only if every joint between them says so.
        line.collideConnected = true;
        world.createJoint(line);
        Vec2 slider = partB.getLocalPoint(gap.middle());
        // The ropes run along the gap's axis in part A's frame, from a point half a worm
        // segment behind its end (a worm's: part A's centre) and from AHEAD_PX beyond that.
        double[] end = gap.endAInPartPx();
        double[] axis = gap.axisInPart();
        double behind = BodyDefinition.SEGMENT_WIDTH_PX / 2;
        rope(world, partA, local(scale, end, axis, -behind), partB, slider, scale.length(ROPE_LENGTH_PX));
        rope(world, partA, local(scale, end, axis, AHEAD_PX - behind), partB, slider,
                scale.length(AHEAD_PX - MIN_SLIDE_PX));
        Vec2 along = gap.axis();
        float half = scale.length(BodyDefinition.SEGMENT_HEIGHT_PX / 2);
        // Across the axis, counter-clockwise of it in jbox2d (up, for a worm), without negative zeros.
        Vec2 up = new Vec2(-along.y * half + 0f, along.x * half + 0f);
        MuscleFibre top = new MuscleFibre(partA, partA.getLocalPoint(gap.endA().add(up)),
                partB, partB.getLocalPoint(gap.endB().add(up)), scale, maxForce);
        MuscleFibre bottom = new MuscleFibre(partA, partA.getLocalPoint(gap.endA().sub(up)),
                partB, partB.getLocalPoint(gap.endB().sub(up)), scale, maxForce);
        return new DrivenJoint() {
            @Override
            public void drive(double[] commands, int first) {
                top.pull(commands[first]);
                bottom.pull(commands[first + 1]);
            }

            @Override
            public double workJoules() {
                return top.work + bottom.work;
            }
        };
    }

    /**
     * The point {@code distancePx} along {@code axis} from {@code endPx} in a part's own frame
     * (pixels, y down) as a jbox2d local point (metres, y up), with no negative zero.
     */
    private static Vec2 local(PixelScale scale, double[] endPx, double[] axis, double distancePx) {
        double x = endPx[0] + axis[0] * distancePx;
        double y = endPx[1] + axis[1] * distancePx;
        return new Vec2(scale.length(x) + 0f, scale.length(-y) + 0f);
    }

    /** A rope joint from {@code anchorA} to {@code anchorB} (local points), at most {@code maxLength} metres. */
    private static void rope(World world, Body partA, Vec2 anchorA, Body partB, Vec2 anchorB, float maxLength) {
        RopeJointDef rope = new RopeJointDef();
        rope.bodyA = partA;
        rope.bodyB = partB;
        rope.localAnchorA.set(anchorA);
        rope.localAnchorB.set(anchorB);
        rope.maxLength = maxLength;
        rope.collideConnected = true;
        world.createJoint(rope);
    }

    /** One muscle between two anchors; its scratch vectors are its own, so nothing is allocated per step. */
    private static final class MuscleFibre {
        private final Body partA;
        private final Vec2 anchorA;
        private final Body partB;
        private final Vec2 anchorB;
        private final double metresPerPixel;
        /** The force cap, N. */
        private final double maxForce;
        private final Vec2 pointA = new Vec2();
        private final Vec2 pointB = new Vec2();
        private final Vec2 velocityA = new Vec2();
        private final Vec2 velocityB = new Vec2();
        private final Vec2 force = new Vec2();
        /** The work done so far, J: each step's |force × the length it shortened by|. */
        private double work;
        /** The force of the step under way (tension, N) and the length at its start, m; NaN before the first. */
        private double lastTension;
        private double lastLength = Double.NaN;

        MuscleFibre(Body partA, Vec2 anchorA, Body partB, Vec2 anchorB, PixelScale scale, double maxForcePx) {
            this.partA = partA;
            this.anchorA = anchorA;
            this.partB = partB;
            this.anchorB = anchorB;
            this.metresPerPixel = scale.metresPerPixel();
            this.maxForce = scale.force(maxForcePx);
        }

        /** Applies this step's force towards {@code restLengthPx}. */
        void pull(double restLengthPx) {
            partA.getWorldPointToOut(anchorA, pointA);
            partB.getWorldPointToOut(anchorB, pointB);
            double dx = pointB.x - pointA.x;
            double dy = pointB.y - pointA.y;
            double length = Math.sqrt(dx * dx + dy * dy);
            if (!Double.isNaN(lastLength)) {
                double done = Math.abs(lastTension * (length - lastLength));
                work += Double.isFinite(done) ? done : 0;
            }
            lastLength = length;
            lastTension = 0;
            if (!(length > 0)) {
                return;
            }
            double ux = dx / length;
            double uy = dy / length;
            partA.getLinearVelocityFromWorldPointToOut(pointA, velocityA);
            partB.getLinearVelocityFromWorldPointToOut(pointB, velocityB);
            double lengthening = (velocityB.x - velocityA.x) * ux + (velocityB.y - velocityA.y) * uy;
            double tension = STIFFNESS * (length - restLengthPx * metresPerPixel) + DAMPING * lengthening;
            // A NaN passes no comparison: it is refused here rather than fed to the solver.
            if (!Double.isFinite(tension)) {
                return;
            }
            tension = Math.max(-maxForce, Math.min(maxForce, tension));
            lastTension = tension;
            force.set((float) (ux * tension), (float) (uy * tension));
            partA.applyForce(force, pointA);
            force.negateLocal();
            partB.applyForce(force, pointB);
        }
    }
}
