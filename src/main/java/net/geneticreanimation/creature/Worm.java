package net.geneticreanimation.creature;

import net.geneticreanimation.brain.Brain;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;

/**
 * The original's worm: five 20 x 10 px boxes of mass 1 lying in a row 20 px above the ground,
 * 10 px apart, each gap joined and driven by a {@link JointDrive}. Sensor i is
 * y(segment i) − y(segment i+1) in original pixels (y down), so the brain sees the numbers the
 * original's brain saw. Joint i follows brain output i.
 *
 * <p>Not thread-safe: it lives in one jbox2d world, stepped by one thread. Nothing is
 * allocated per step.
 */
public final class Worm implements Creature {
    public static final int SEGMENTS = 5;
    public static final int JOINTS = SEGMENTS - 1;
    /** The brain has one node per segment, fully connected. */
    public static final int GENOME_LENGTH = SEGMENTS * SEGMENTS;

    public static final double SEGMENT_WIDTH_PX = 20;
    public static final double SEGMENT_HEIGHT_PX = 10;
    public static final double SEGMENT_MASS_KG = 1;
    /** Centre of segment i is at x = SPACING_PX · i + FIRST_X_PX. */
    public static final double SPACING_PX = 30;
    public static final double FIRST_X_PX = -360;
    public static final double START_Y_PX = 170;
    /** The original kicks the worm off by spinning its last segment. */
    public static final double KICK_OFF_ANGULAR_VELOCITY = 0.5;
    /** The segment whose displacement is the fitness: the rightmost (front). */
    public static final int TRACKED_SEGMENT = SEGMENTS - 1;

    private final PixelScale scale;
    private final Body[] segments = new Body[SEGMENTS];
    private final DrivenJoint[] joints = new DrivenJoint[JOINTS];
    /** Rest angles in jbox2d's sense (mirrored from the original's). */
    private final double[] restAngles = new double[JOINTS];
    private final double[] sensors = new double[JOINTS];

    /** Builds the worm into {@code world}. */
    public Worm(World world, PixelScale scale, JointDrive drive, float friction) {
        this.scale = scale;
        PolygonShape box = new PolygonShape();
        box.setAsBox(scale.length(SEGMENT_WIDTH_PX / 2), scale.length(SEGMENT_HEIGHT_PX / 2));
        FixtureDef fixture = new FixtureDef();
        fixture.shape = box;
        fixture.density = (float) (SEGMENT_MASS_KG
                / (scale.length(SEGMENT_WIDTH_PX) * scale.length(SEGMENT_HEIGHT_PX)));
        fixture.friction = friction;
        fixture.restitution = 0f;
        for (int i = 0; i < SEGMENTS; i++) {
            BodyDef def = new BodyDef();
            def.type = BodyType.DYNAMIC;
            def.position.set(scale.x(startXPx(i)), scale.y(START_Y_PX));
            segments[i] = world.createBody(def);
            segments[i].createFixture(fixture);
        }
        segments[SEGMENTS - 1].setAngularVelocity(
                (float) PixelScale.mirrorAngle(KICK_OFF_ANGULAR_VELOCITY));
        float y = scale.y(START_Y_PX);
        for (int i = 0; i < JOINTS; i++) {
            double gapMiddle = (startXPx(i) + startXPx(i + 1)) / 2;
            Gap gap = new Gap(new Vec2(scale.x(startXPx(i) + SEGMENT_WIDTH_PX / 2), y),
                    new Vec2(scale.x(gapMiddle), y), new Vec2(scale.x(startXPx(i + 1) - SEGMENT_WIDTH_PX / 2), y));
            joints[i] = drive.join(world, segments[i], segments[i + 1], gap, scale);
        }
    }

    /** x of segment i's centre at the start, in original pixels. */
    public static double startXPx(int i) {
        return SPACING_PX * i + FIRST_X_PX;
    }

    @Override
    public int genomeLength() {
        return GENOME_LENGTH;
    }

    @Override
    public void act(Brain brain) {
        for (int i = 0; i < JOINTS; i++) {
            sensors[i] = scale.yPx(segments[i].getPosition().y) - scale.yPx(segments[i + 1].getPosition().y);
        }
        brain.think(sensors);
        for (int i = 0; i < JOINTS; i++) {
            double target = PixelScale.mirrorAngle(brain.targetAngle(i));
            restAngles[i] = Effector.ORIGINAL.nextRestAngle(restAngles[i], target);
            joints[i].drive(restAngles[i]);
        }
    }

    @Override
    public double trackedXPx() {
        return scale.xPx(segments[TRACKED_SEGMENT].getPosition().x);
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
        double[] x = new double[SEGMENTS];
        double[] y = new double[SEGMENTS];
        double[] a = new double[SEGMENTS];
        for (int i = 0; i < SEGMENTS; i++) {
            x[i] = scale.xPx(segments[i].getPosition().x);
            y[i] = scale.yPx(segments[i].getPosition().y);
            a[i] = PixelScale.mirrorAngle(segments[i].getAngle());
        }
        return new Pose(x, y, a);
    }

    /** Joint i's rest angle as last set, rad (jbox2d's sense); for open-loop benchmarks. */
    public double restAngle(int joint) {
        return restAngles[joint];
    }

    /** Drives joint i towards {@code restAngle} directly, bypassing sensors, brain and effector; for open-loop benchmarks. */
    public void holdRestAngle(int joint, double restAngle) {
        restAngles[joint] = restAngle;
        joints[joint].drive(restAngle);
    }
}
