package net.geneticreanimation.creature;

import java.util.Optional;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.World;

/**
 * The smallest world a joint drive works in: two worm segments (20 × 10 px, 1 kg) lying straight
 * in a row with the worm's 10 px gap between them, in a real jbox2d world without gravity or
 * ground, at the default scale (0.02 m per px) and step (1/60 s). Angles are jbox2d's. Not
 * thread-safe: one per test.
 */
final class TwoSegments {
    static final PixelScale SCALE = new PixelScale(0.02);
    static final float STEP = 1f / 60;
    /** The left segment's centre, px (the right one's is {@link BodyDefinition#SEGMENT_SPACING_PX} ahead). */
    static final double LEFT_X_PX = 100;
    static final double Y_PX = 100;

    final World world;
    final Body left;
    final Body right;
    final DrivenJoint joint;

    /** The two segments joined by {@code drive}, the gap without angle limits. */
    TwoSegments(JointDrive drive) {
        this(drive, Optional.empty(), new Vec2(0, 0));
    }

    /** The two segments joined by {@code drive} across a gap with {@code limits}, under {@code gravity} (m/s²). */
    TwoSegments(JointDrive drive, Optional<Gap.Limits> limits, Vec2 gravity) {
        world = new World(gravity);
        left = segment(LEFT_X_PX);
        right = segment(LEFT_X_PX + BodyDefinition.SEGMENT_SPACING_PX);
        double half = BodyDefinition.SEGMENT_WIDTH_PX / 2;
        double gapMiddle = LEFT_X_PX + BodyDefinition.SEGMENT_SPACING_PX / 2;
        Gap gap = new Gap(point(LEFT_X_PX + half), point(gapMiddle), point(LEFT_X_PX + BodyDefinition.SEGMENT_SPACING_PX - half),
                new Vec2(1, 0), limits, new double[] {half, 0}, new double[] {1, 0});
        joint = drive.join(world, left, right, gap, SCALE);
    }

    private static Vec2 point(double xPx) {
        return new Vec2(SCALE.x(xPx), SCALE.y(Y_PX));
    }

    private Body segment(double xPx) {
        BodyDef def = new BodyDef();
        def.type = BodyType.DYNAMIC;
        def.position.set(point(xPx));
        Body body = world.createBody(def);
        PolygonShape box = new PolygonShape();
        float halfWidth = SCALE.length(BodyDefinition.SEGMENT_WIDTH_PX / 2);
        float halfHeight = SCALE.length(BodyDefinition.SEGMENT_HEIGHT_PX / 2);
        box.setAsBox(halfWidth, halfHeight);
        body.createFixture(box, (float) (BodyDefinition.SEGMENT_MASS_KG / (4 * halfWidth * halfHeight)));
        return body;
    }

    /** Drives the joint with {@code commands} and steps the world, {@code steps} times. */
    void hold(int steps, double... commands) {
        for (int i = 0; i < steps; i++) {
            joint.drive(commands, 0);
            world.step(STEP, 8, 3);
        }
    }

    /** The bend: the right segment's angle less the left one's, jbox2d's sense (counter-clockwise). */
    double bend() {
        return right.getAngle() - left.getAngle();
    }

    /** The distance between the segments' centres, px. */
    double centresApartPx() {
        return right.getPosition().sub(left.getPosition()).length() / SCALE.metresPerPixel();
    }

    /** The pair's angular momentum about its centre of mass, kg·m²/s. */
    double angularMomentum() {
        Vec2 centre = left.getWorldCenter().add(right.getWorldCenter()).mul(0.5f);
        double total = 0;
        for (Body body : new Body[] {left, right}) {
            Vec2 r = body.getWorldCenter().sub(centre);
            Vec2 v = body.getLinearVelocity();
            // The boxes' centres are their origins, so getInertia is about the centre of mass.
            total += body.getInertia() * body.getAngularVelocity() + body.getMass() * Vec2.cross(r, v);
        }
        return total;
    }

    /** The scale of the pair's turning, kg·m²/s: the sum of the segments' spins about their own centres. */
    double spin() {
        return Math.abs(left.getInertia() * left.getAngularVelocity()) + Math.abs(right.getInertia() * right.getAngularVelocity());
    }

    /** Whether the pair's angular momentum stays within a hundredth of its turning, as it does with no torque from outside. */
    boolean keepsItsAngularMomentum() {
        return Math.abs(angularMomentum()) <= 0.01 * spin() + 1e-9;
    }
}
