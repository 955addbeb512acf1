package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Animal;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.junit.jupiter.api.Test;

/**
 * The joint drives' mechanics, in zero gravity with every rest angle held at 0.5 rad (the
 * original's experiment) and nothing else in the world, so no ground or wall can push: the original's rod and spring push the worm with unequal lever arms,
 * so it gains angular momentum from nothing and can turn itself in the air; a revolute joint's
 * equal and opposite torques cannot.
 */
class JointMechanismTest {
    private static final int STEPS = 600;
    private static final double REST_ANGLE = 0.5;

    static PhysicsSettings physics(JointKind joint, double gravity) {
        return SimulationFixtures.PHYSICS.withJoint(joint).withGravity(gravity);
    }

    /** The worm's angular momentum about its centre of mass, in the original's kg·px²/s (y down, clockwise positive). */
    private static double angularMomentum(org.jbox2d.dynamics.World world, PixelScale scale) {
        double mass = 0;
        double cx = 0;
        double cy = 0;
        for (Body b = world.getBodyList(); b != null; b = b.getNext()) {
            if (b.getType() == BodyType.DYNAMIC) {
                mass += b.getMass();
                cx += b.getMass() * b.getWorldCenter().x;
                cy += b.getMass() * b.getWorldCenter().y;
            }
        }
        cx /= mass;
        cy /= mass;
        double momentum = 0;
        for (Body b = world.getBodyList(); b != null; b = b.getNext()) {
            if (b.getType() == BodyType.DYNAMIC) {
                Vec2 c = b.getWorldCenter();
                Vec2 v = b.getLinearVelocity();
                momentum += b.getInertia() * b.getAngularVelocity()
                        + b.getMass() * ((c.x - cx) * v.y - (c.y - cy) * v.x);
            }
        }
        double metresPerPixel = scale.length(1);
        return PixelScale.mirrorAngle(momentum) / (metresPerPixel * metresPerPixel);
    }

    /** The largest change of angular momentum from the start over 600 steps, kg·px²/s. */
    private static double largestDrift(JointKind joint) {
        PhysicsSettings physics = physics(joint, 0);
        org.jbox2d.dynamics.World world = new org.jbox2d.dynamics.World(new Vec2(0, 0));
        world.setAllowSleep(false);
        Animal worm = new Animal(world, Blueprint.ORIGINAL, physics.scale(), physics.drive(), physics.surface(), physics.bristles());
        double start = angularMomentum(world, physics.scale());
        double drift = 0;
        for (int step = 0; step < STEPS; step++) {
            for (int i = 0; i < BodyDefinition.WORM.jointCount(); i++) {
                worm.holdRestAngle(i, PixelScale.mirrorAngle(REST_ANGLE));
            }
            world.step((float) physics.timeStep(), physics.velocityIterations(), physics.positionIterations());
            drift = Math.max(drift, Math.abs(angularMomentum(world, physics.scale()) - start));
        }
        return drift;
    }

    @Test
    void theOriginalJointGainsAngularMomentumFromNothing() {
        // The original drifted to about 600 kg·px²/s (measured here: about 700); the kick-off
        // spin alone is 21.
        assertThat(largestDrift(JointKind.ORIGINAL)).isGreaterThan(100);
    }

    /** What is left is float rounding: measured, 0.25 and 0.15 kg·px²/s, against the kick-off's 21. */
    @Test
    void theServoConservesAngularMomentum() {
        assertThat(largestDrift(JointKind.SERVO)).isLessThan(1);
    }

    @Test
    void theRevoluteSpringConservesAngularMomentum() {
        assertThat(largestDrift(JointKind.REVOLUTE_SPRING)).isLessThan(1);
    }
}
