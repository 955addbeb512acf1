package net.geneticreanimation.creature;

import java.util.Arrays;
import java.util.Optional;
import java.util.function.Function;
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
 * An animal of a {@link BodyDefinition}'s parts, each joint driven by a {@link JointDrive}: the
 * worm of {@code segments=N} (boxes of mass 1 in a row 20 px above the ground, 10 px apart) or
 * any body file's. Each step its {@link Sensors} read the body into the brain's inputs, and each
 * brain output sets one command, joint after joint: a joint of one output follows the next
 * output, the muscles' two (top, then bottom) the next two. With {@link Blueprint#ORIGINAL} this
 * is the original's worm: five segments, and input i is y(segment i) − y(segment i+1) in
 * original pixels (y down), the numbers the original's brain saw.
 *
 * <p>Not thread-safe: it lives in one jbox2d world, stepped by one thread. Nothing is
 * allocated per step.
 */
public final class Animal implements Creature, SensedBody {
    /** The original kicks the worm off by spinning its front segment; every body's tracked part gets that spin. */
    private static final double KICK_OFF_ANGULAR_VELOCITY = 0.5;

    private final PixelScale scale;
    private final BodyDefinition body;
    private final Sensors sensors;
    private final Body[] parts;
    private final JointDrive[] drives;
    /** Joint j's first command: the commands of joint j are firstCommand[j] .. firstCommand[j + 1] - 1. */
    private final int[] firstCommand;
    private final DrivenJoint[] joints;
    /** The task's target, px along x; NaN when it has none. */
    private double targetXPx = Double.NaN;
    /** One per brain output: rest angles in jbox2d's sense (mirrored from the original's), or rest lengths. */
    private final double[] commands;
    private final double[] inputs;
    /** The ground under the animal, for the sensors that see it. */
    private final Terrain terrain;
    /** The water's drag on each part, or null in air; each part's half extents in metres. */
    private final Medium.Drag drag;
    private final float[] halfWidths;
    private final float[] halfHeights;
    private int steps;

    /** Builds the animal of {@code blueprint} with every joint of {@code drive}'s kind; for tests and benchmarks. */
    public Animal(World world, Blueprint blueprint, PixelScale scale, JointDrive drive, Surface surface, Setae setae) {
        this(world, blueprint, scale, drive, kind -> drive, surface, setae);
    }

    /**
     * Builds the animal of {@code blueprint} into {@code world}: each joint the body gives a
     * drive of its own with the drive {@code ownDrives} makes of that kind, every other joint
     * with {@code runDrive} (the run's {@code joint}), every part of {@code surface} with
     * {@code setae} on it.
     */
    public Animal(World world, Blueprint blueprint, PixelScale scale, JointDrive runDrive,
                  Function<JointKind, JointDrive> ownDrives, Surface surface, Setae setae) {
        this(world, blueprint, scale, runDrive, ownDrives, surface, setae, Terrain.FLAT, Medium.AIR, 0);
    }

    /**
     * Builds the animal as above, standing on {@code terrain}'s start (which the world's ground
     * must be), in {@code medium} with water's {@code dragPx} (kg/(px s)).
     */
    public Animal(World world, Blueprint blueprint, PixelScale scale, JointDrive runDrive,
                  Function<JointKind, JointDrive> ownDrives, Surface surface, Setae setae, Terrain terrain,
                  Medium medium, double dragPx) {
        this.scale = scale;
        this.terrain = terrain;
        this.drag = medium == Medium.WATER ? new Medium.Drag(dragPx, scale) : null;
        this.body = terrain.placed(blueprint.body());
        this.sensors = blueprint.sensors();
        int count = body.partCount();
        this.parts = new Body[count];
        this.drives = new JointDrive[body.jointCount()];
        this.firstCommand = new int[body.jointCount() + 1];
        for (int j = 0; j < this.drives.length; j++) {
            this.drives[j] = body.joint(j).drive().map(ownDrives).orElse(runDrive);
            if (this.drives[j].outputsPerGap() != blueprint.driveOf(j).outputsPerGap()) {
                throw new IllegalArgumentException("joint " + body.joint(j).name() + "'s drive takes "
                        + this.drives[j].outputsPerGap() + " outputs, the blueprint's brain gives it "
                        + blueprint.driveOf(j).outputsPerGap());
            }
            firstCommand[j + 1] = firstCommand[j] + this.drives[j].outputsPerGap();
        }
        this.joints = new DrivenJoint[body.jointCount()];
        this.commands = new double[firstCommand[body.jointCount()]];
        for (int j = 0; j < this.drives.length; j++) {
            Arrays.fill(commands, firstCommand[j], firstCommand[j + 1], this.drives[j].initialCommand());
        }
        this.inputs = new double[sensors.count(body)];
        this.halfWidths = new float[count];
        this.halfHeights = new float[count];
        for (int i = 0; i < count; i++) {
            BodyDefinition.Part part = body.part(i);
            halfWidths[i] = scale.length(part.widthPx() / 2);
            halfHeights[i] = scale.length(part.heightPx() / 2);
            PolygonShape box = new PolygonShape();
            box.setAsBox(scale.length(part.widthPx() / 2), scale.length(part.heightPx() / 2));
            FixtureDef fixture = surface.fixture(box);
            fixture.density = (float) (part.density() * BodyDefinition.SEGMENT_MASS_KG
                    / (scale.length(BodyDefinition.SEGMENT_WIDTH_PX) * scale.length(BodyDefinition.SEGMENT_HEIGHT_PX)));
            BodyDef def = new BodyDef();
            def.type = BodyType.DYNAMIC;
            def.position.set(scale.x(part.xPx()), scale.y(part.yPx()));
            def.angle = jbox2dAngle(part.angle());
            parts[i] = world.createBody(def);
            parts[i].createFixture(fixture);
        }
        setae.grow(world);
        parts[body.tracked()].setAngularVelocity(
                (float) PixelScale.mirrorAngle(KICK_OFF_ANGULAR_VELOCITY));
        for (int j = 0; j < joints.length; j++) {
            BodyDefinition.Joint joint = body.joint(j);
            joints[j] = this.drives[j].join(world, parts[joint.partA()], parts[joint.partB()], gap(joint), scale);
        }
    }

    /** An angle of a body file (the original's sense) in jbox2d's, with no negative zero. */
    private static float jbox2dAngle(double angle) {
        return angle == 0 ? 0f : (float) PixelScale.mirrorAngle(angle);
    }

    /** Where {@code joint}'s gap is, from the body's pixels: see {@link Gap}. */
    private Gap gap(BodyDefinition.Joint joint) {
        BodyDefinition.Part a = body.part(joint.partA());
        BodyDefinition.Part b = body.part(joint.partB());
        double[] endA = a.nearestPoint(joint.xPx(), joint.yPx());
        double[] endB = b.nearestPoint(joint.xPx(), joint.yPx());
        double dx = endB[0] - endA[0];
        double dy = endB[1] - endA[1];
        double length = Math.sqrt(dx * dx + dy * dy);
        // The axis in jbox2d's frame: y mirrored, and no negative zero.
        Vec2 axis = new Vec2((float) (dx / length) + 0f, (float) (-dy / length) + 0f);
        Optional<Gap.Limits> limits = joint.limits().map(l -> new Gap.Limits(
                (float) PixelScale.mirrorAngle(l.upper()) + 0f, (float) PixelScale.mirrorAngle(l.lower()) + 0f));
        double ux = dx / length;
        double uy = dy / length;
        double[] axisInA = a.intoFrame(ux, uy);
        return new Gap(new Vec2(scale.x(endA[0]), scale.y(endA[1])), new Vec2(scale.x(joint.xPx()), scale.y(joint.yPx())),
                new Vec2(scale.x(endB[0]), scale.y(endB[1])), axis, limits, body.endInPart(joint.partA(), joint), axisInA);
    }

    /** In water, pushes each part with the drag on its faces for the coming step; in air, nothing. */
    public void meetMedium() {
        if (drag == null) {
            return;
        }
        for (int i = 0; i < parts.length; i++) {
            drag.push(parts[i], halfWidths[i], halfHeights[i]);
        }
    }

    @Override
    public double groundYPx(double xPx) {
        return terrain.groundYPx(xPx);
    }

    @Override
    public void act(Brain brain) {
        steps++;
        sensors.read(this, steps, inputs);
        brain.think(inputs);
        for (int j = 0; j < joints.length; j++) {
            JointDrive drive = drives[j];
            for (int k = firstCommand[j]; k < firstCommand[j + 1]; k++) {
                commands[k] = drive.nextCommand(commands[k], drive.target(brain.output(k)));
            }
        }
        for (int j = 0; j < joints.length; j++) {
            joints[j].drive(commands, firstCommand[j]);
        }
    }

    /** The length of joint j's gap, px: see {@link BodyDefinition#gapLengthPx}. */
    public double gapLengthPx(int joint) {
        return body.gapLengthPx(joint, this);
    }

    @Override
    public double workPx() {
        double joules = 0;
        for (DrivenJoint joint : joints) {
            joules += joint.workJoules();
        }
        return joules / (scale.metresPerPixel() * scale.metresPerPixel());
    }

    @Override
    public void aimAt(double xPx) {
        targetXPx = xPx;
    }

    @Override
    public double targetXPx() {
        return targetXPx;
    }

    @Override
    public double trackedXPx() {
        return xPx(body.tracked());
    }

    @Override
    public int parts() {
        return parts.length;
    }

    @Override
    public int joints() {
        return joints.length;
    }

    @Override
    public int jointPartA(int joint) {
        return body.joint(joint).partA();
    }

    @Override
    public int jointPartB(int joint) {
        return body.joint(joint).partB();
    }

    @Override
    public int tracked() {
        return body.tracked();
    }

    @Override
    public int headingRear() {
        return body.headingRear();
    }

    /** The body this animal was built from. */
    public BodyDefinition body() {
        return body;
    }

    @Override
    public double xPx(int i) {
        return scale.xPx(parts[i].getPosition().x);
    }

    @Override
    public double yPx(int i) {
        return scale.yPx(parts[i].getPosition().y);
    }

    @Override
    public double angle(int i) {
        return PixelScale.mirrorAngle(parts[i].getAngle());
    }

    @Override
    public double depthBelowCentrePx(int i) {
        return body.part(i).verticalHalfExtentPx(parts[i].getAngle());
    }

    @Override
    public boolean touchesGround(int i) {
        for (ContactEdge edge = parts[i].getContactList(); edge != null; edge = edge.next) {
            if (edge.other.getType() == BodyType.STATIC && edge.contact.isTouching()) {
                return true;
            }
        }
        return false;
    }

    @Override
    public boolean isSound(double boundPx, double speedBoundPx) {
        for (Body part : parts) {
            Vec2 p = part.getPosition();
            Vec2 v = part.getLinearVelocity();
            // Written so that NaN fails every test: !(a < b) is true for NaN.
            if (!(Math.abs(scale.xPx(p.x)) < boundPx) || !(Math.abs(scale.yPx(p.y)) < boundPx)
                    || !(Math.abs(scale.xPx(v.x)) < speedBoundPx) || !(Math.abs(scale.xPx(v.y)) < speedBoundPx)
                    || !Float.isFinite(part.getAngle()) || !Float.isFinite(part.getAngularVelocity())) {
                return false;
            }
        }
        return true;
    }

    /** Brain outputs, one command each: every joint's drive's outputs. */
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

    /** Joint j's rest angle as last set, rad (jbox2d's sense); for open-loop benchmarks of one-output joints. */
    public double restAngle(int joint) {
        return commands[firstCommand[joint]];
    }

    /**
     * Sets output k's command directly, bypassing sensors, brain and effector, and drives its gap
     * with it; for open-loop benchmarks and tests.
     */
    public void holdCommand(int output, double command) {
        commands[output] = command;
        int joint = 0;
        while (firstCommand[joint + 1] <= output) {
            joint++;
        }
        joints[joint].drive(commands, firstCommand[joint]);
    }

    /** Drives joint j towards {@code restAngle} directly, bypassing sensors, brain and effector; for open-loop benchmarks. */
    public void holdRestAngle(int joint, double restAngle) {
        holdCommand(firstCommand[joint], restAngle);
    }

    /** Places part i at a pose (original pixels and angle) at rest; for tests of the sensors. */
    void place(int i, double xPx, double yPx, double angle) {
        parts[i].setTransform(new Vec2(scale.x(xPx), scale.y(yPx)), (float) PixelScale.mirrorAngle(angle));
        parts[i].setLinearVelocity(new Vec2());
        parts[i].setAngularVelocity(0f);
    }
}
