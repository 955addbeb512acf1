package net.geneticreanimation.creature;

import java.util.Arrays;
import net.geneticreanimation.brain.Brain;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.contacts.ContactEdge;

/**
 * A worm of a {@link BodyPlan}'s boxes of mass 1 lying in a row 20 px above the ground, 10 px
 * apart, each gap joined and driven by a {@link JointDrive}. Each step its {@link Sensors} read
 * the body into the brain's inputs, and each brain output sets one command: with one output per
 * gap, joint i follows output i; with the muscles' two, gap i follows outputs 2i (top) and
 * 2i + 1 (bottom). With
 * {@link Blueprint#ORIGINAL} this is the original's worm: five segments, and input i is
 * y(segment i) − y(segment i+1) in original pixels (y down), the numbers the original's brain saw.
 *
 * <p>Not thread-safe: it lives in one jbox2d world, stepped by one thread. Nothing is
 * allocated per step.
 */
public final class Worm implements Creature, SensedBody {
    private final PixelScale scale;
    private final BodyPlan plan;
    private final Sensors sensors;
    private final Body[] segments;
    private final JointDrive drive;
    private final int outputsPerGap;
    private final DrivenJoint[] joints;
    /** One per brain output: rest angles in jbox2d's sense (mirrored from the original's), or rest lengths. */
    private final double[] commands;
    private final double[] inputs;
    private int steps;

    /**
     * Builds the worm of {@code blueprint} into {@code world}, every joint of {@code drive}'s
     * kind, every segment of {@code surface} with {@code setae} on it.
     */
    public Worm(World world, Blueprint blueprint, PixelScale scale, JointDrive drive, Surface surface, Setae setae) {
        this.scale = scale;
        this.plan = blueprint.body();
        this.sensors = blueprint.sensors();
        int count = plan.segments();
        this.segments = new Body[count];
        this.drive = drive;
        this.outputsPerGap = drive.outputsPerGap();
        if (blueprint.outputsPerGap() != outputsPerGap) {
            throw new IllegalArgumentException("the blueprint's brain has " + blueprint.outputsPerGap()
                    + " outputs per gap, the joint needs " + outputsPerGap);
        }
        this.joints = new DrivenJoint[plan.joints()];
        this.commands = new double[plan.joints() * outputsPerGap];
        Arrays.fill(commands, drive.initialCommand());
        this.inputs = new double[sensors.count(plan)];
        PolygonShape box = new PolygonShape();
        box.setAsBox(scale.length(BodyPlan.SEGMENT_WIDTH_PX / 2), scale.length(BodyPlan.SEGMENT_HEIGHT_PX / 2));
        FixtureDef fixture = surface.fixture(box);
        fixture.density = (float) (BodyPlan.SEGMENT_MASS_KG
                / (scale.length(BodyPlan.SEGMENT_WIDTH_PX) * scale.length(BodyPlan.SEGMENT_HEIGHT_PX)));
        for (int i = 0; i < count; i++) {
            BodyDef def = new BodyDef();
            def.type = BodyType.DYNAMIC;
            def.position.set(scale.x(BodyPlan.startXPx(i)), scale.y(BodyPlan.START_Y_PX));
            segments[i] = world.createBody(def);
            segments[i].createFixture(fixture);
        }
        setae.grow(world);
        segments[plan.tracked()].setAngularVelocity(
                (float) PixelScale.mirrorAngle(BodyPlan.KICK_OFF_ANGULAR_VELOCITY));
        float y = scale.y(BodyPlan.START_Y_PX);
        for (int i = 0; i < joints.length; i++) {
            double gapMiddle = (BodyPlan.startXPx(i) + BodyPlan.startXPx(i + 1)) / 2;
            Gap gap = new Gap(new Vec2(scale.x(BodyPlan.startXPx(i) + BodyPlan.SEGMENT_WIDTH_PX / 2), y),
                    new Vec2(scale.x(gapMiddle), y),
                    new Vec2(scale.x(BodyPlan.startXPx(i + 1) - BodyPlan.SEGMENT_WIDTH_PX / 2), y));
            joints[i] = drive.join(world, segments[i], segments[i + 1], gap, scale);
        }
    }

    @Override
    public void act(Brain brain) {
        steps++;
        sensors.read(this, steps, inputs);
        brain.think(inputs);
        for (int k = 0; k < commands.length; k++) {
            commands[k] = drive.nextCommand(commands[k], drive.target(brain.output(k)));
        }
        for (int i = 0; i < joints.length; i++) {
            joints[i].drive(commands, i * outputsPerGap);
        }
    }

    /** The length of gap i, px: see {@link Pose#gapLengthPx(int)}. */
    public double gapLengthPx(int gap) {
        return Pose.gapLengthPx(xPx(gap), yPx(gap), angle(gap), xPx(gap + 1), yPx(gap + 1), angle(gap + 1));
    }

    @Override
    public double trackedXPx() {
        return xPx(plan.tracked());
    }

    @Override
    public int segments() {
        return segments.length;
    }

    @Override
    public double xPx(int i) {
        return scale.xPx(segments[i].getPosition().x);
    }

    @Override
    public double yPx(int i) {
        return scale.yPx(segments[i].getPosition().y);
    }

    @Override
    public double angle(int i) {
        return PixelScale.mirrorAngle(segments[i].getAngle());
    }

    @Override
    public boolean touchesGround(int i) {
        for (ContactEdge edge = segments[i].getContactList(); edge != null; edge = edge.next) {
            if (edge.other.getType() == BodyType.STATIC && edge.contact.isTouching()) {
                return true;
            }
        }
        return false;
    }

    @Override
    public boolean isSound(double boundPx, double speedBoundPx) {
        for (Body segment : segments) {
            Vec2 p = segment.getPosition();
            Vec2 v = segment.getLinearVelocity();
            // Written so that NaN fails every test: !(a < b) is true for NaN.
            if (!(Math.abs(scale.xPx(p.x)) < boundPx) || !(Math.abs(scale.yPx(p.y)) < boundPx)
                    || !(Math.abs(scale.xPx(v.x)) < speedBoundPx) || !(Math.abs(scale.xPx(v.y)) < speedBoundPx)
                    || !Float.isFinite(segment.getAngle()) || !Float.isFinite(segment.getAngularVelocity())) {
                return false;
            }
        }
        return true;
    }

    /** The joints, one per gap. */
    public int joints() {
        return joints.length;
    }

    /** Brain outputs, one command each: joints() × the drive's outputs per gap. */
    public int outputs() {
        return commands.length;
    }

    /**
     * Output k's command as last set (a rest angle, rad in jbox2d's sense, or a muscle's rest
     * length, px); for open-loop benchmarks and tests.
     */
    public double command(int output) {
        return commands[output];
    }

    /** Joint i's rest angle as last set, rad (jbox2d's sense); for open-loop benchmarks of one-output joints. */
    public double restAngle(int joint) {
        return commands[joint];
    }

    /**
     * Sets output k's command directly, bypassing sensors, brain and effector, and drives its gap
     * with it; for open-loop benchmarks and tests.
     */
    public void holdCommand(int output, double command) {
        commands[output] = command;
        int gap = output / outputsPerGap;
        joints[gap].drive(commands, gap * outputsPerGap);
    }

    /** Drives joint i towards {@code restAngle} directly, bypassing sensors, brain and effector; for open-loop benchmarks. */
    public void holdRestAngle(int joint, double restAngle) {
        holdCommand(joint, restAngle);
    }

    /** Places segment i at a pose (original pixels and angle) at rest; for tests of the sensors. */
    void place(int i, double xPx, double yPx, double angle) {
        segments[i].setTransform(new Vec2(scale.x(xPx), scale.y(yPx)), (float) PixelScale.mirrorAngle(angle));
        segments[i].setLinearVelocity(new Vec2());
        segments[i].setAngularVelocity(0f);
    }
}
