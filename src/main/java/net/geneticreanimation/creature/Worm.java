package net.geneticreanimation.creature;

import net.geneticreanimation.brain.Brain;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.contacts.ContactEdge;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;

/**
 * A worm of a {@link BodyPlan}'s boxes of mass 1 lying in a row 20 px above the ground, joined
 * at the middle of each gap by a revolute joint whose motor is a {@link Servo}. Each step its
 * {@link Sensors} read the body into the brain's inputs and joint i follows brain output i.
 * With {@link Blueprint#ORIGINAL} this is the original's worm: five segments, and input i is
 * y(segment i) − y(segment i+1) in original pixels (y down), the numbers the original's brain saw.
 *
 * <p>Not thread-safe: it lives in one jbox2d world, stepped by one thread. Nothing is
 * allocated per step.
 */
public final class Worm implements Creature, SensedBody {
    private final PixelScale scale;
    private final Servo servo;
    private final BodyPlan plan;
    private final Sensors sensors;
    private final Body[] segments;
    private final RevoluteJoint[] joints;
    /** Rest angles in jbox2d's sense (mirrored from the original's). */
    private final double[] restAngles;
    private final double[] inputs;
    private int steps;

    /** Builds the worm of {@code blueprint} into {@code world}. */
    public Worm(World world, Blueprint blueprint, PixelScale scale, Servo servo, float friction) {
        this.scale = scale;
        this.servo = servo;
        this.plan = blueprint.body();
        this.sensors = blueprint.sensors();
        int count = plan.segments();
        this.segments = new Body[count];
        this.joints = new RevoluteJoint[plan.joints()];
        this.restAngles = new double[plan.joints()];
        this.inputs = new double[sensors.count(plan)];
        PolygonShape box = new PolygonShape();
        box.setAsBox(scale.length(BodyPlan.SEGMENT_WIDTH_PX / 2), scale.length(BodyPlan.SEGMENT_HEIGHT_PX / 2));
        FixtureDef fixture = new FixtureDef();
        fixture.shape = box;
        fixture.density = (float) (BodyPlan.SEGMENT_MASS_KG
                / (scale.length(BodyPlan.SEGMENT_WIDTH_PX) * scale.length(BodyPlan.SEGMENT_HEIGHT_PX)));
        fixture.friction = friction;
        fixture.restitution = 0f;
        for (int i = 0; i < count; i++) {
            BodyDef def = new BodyDef();
            def.type = BodyType.DYNAMIC;
            def.position.set(scale.x(BodyPlan.startXPx(i)), scale.y(BodyPlan.START_Y_PX));
            segments[i] = world.createBody(def);
            segments[i].createFixture(fixture);
        }
        segments[plan.tracked()].setAngularVelocity(
                (float) PixelScale.mirrorAngle(BodyPlan.KICK_OFF_ANGULAR_VELOCITY));
        float torque = scale.torque(servo.maxTorque());
        for (int i = 0; i < joints.length; i++) {
            RevoluteJointDef def = new RevoluteJointDef();
            double gapMiddle = (BodyPlan.startXPx(i) + BodyPlan.startXPx(i + 1)) / 2;
            def.initialize(segments[i], segments[i + 1], new Vec2(scale.x(gapMiddle), scale.y(BodyPlan.START_Y_PX)));
            def.enableMotor = true;
            def.maxMotorTorque = torque;
            def.motorSpeed = 0f;
            joints[i] = (RevoluteJoint) world.createJoint(def);
        }
    }

    @Override
    public void act(Brain brain) {
        steps++;
        sensors.read(this, steps, inputs);
        brain.think(inputs);
        for (int i = 0; i < joints.length; i++) {
            double target = PixelScale.mirrorAngle(brain.targetAngle(i));
            restAngles[i] = servo.nextRestAngle(restAngles[i], target);
            joints[i].setMotorSpeed(servo.motorSpeed(restAngles[i], joints[i].getJointAngle()));
        }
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

    @Override
    public Pose pose() {
        int count = segments.length;
        double[] x = new double[count];
        double[] y = new double[count];
        double[] a = new double[count];
        boolean[] touching = new boolean[count];
        for (int i = 0; i < count; i++) {
            x[i] = xPx(i);
            y[i] = yPx(i);
            a[i] = angle(i);
            touching[i] = touchesGround(i);
        }
        return new Pose(x, y, a, touching);
    }

    /** The joints, one per gap. */
    public int joints() {
        return joints.length;
    }

    /** Joint i's motor speed as last set, rad/s (jbox2d's sense); for open-loop benchmarks. */
    public float motorSpeed(int joint) {
        return joints[joint].getMotorSpeed();
    }

    /** Sets joint i's motor speed directly, bypassing brain and servo; for open-loop benchmarks. */
    public void setMotorSpeed(int joint, float speed) {
        joints[joint].setMotorSpeed(speed);
    }

    /** Places segment i at a pose (original pixels and angle) at rest; for tests of the sensors. */
    void place(int i, double xPx, double yPx, double angle) {
        segments[i].setTransform(new Vec2(scale.x(xPx), scale.y(yPx)), (float) PixelScale.mirrorAngle(angle));
        segments[i].setLinearVelocity(new Vec2());
        segments[i].setAngularVelocity(0f);
    }
}
