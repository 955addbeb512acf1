package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.RevoluteSpring;
import net.geneticreanimation.creature.RodSpring;
import net.geneticreanimation.creature.Servo;
import net.geneticreanimation.creature.Animal;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.junit.jupiter.api.Test;

/** Bristles and joint strength, on the real physics: what they change, and that 1 changes nothing. */
class EffectorSettingsTest {
    /** Slow enough that a worm sliding backwards stops well before the wall, 20 px behind it. */
    private static final double PUSH_PX_PER_S = 6;

    /**
     * How far a straight worm lying on the ground slides, px (positive to the right, towards its
     * head), when every segment is pushed at {@code pxPerSecond} along the ground and left to
     * friction; its servos hold it straight.
     */
    private static double slide(PhysicsSettings physics, double pxPerSecond) {
        Arena arena = new Arena(physics.withJoint(JointKind.SERVO));
        Animal worm = arena.addAnimal(Blueprint.ORIGINAL.forJoint(JointKind.SERVO));
        for (int step = 0; step < 240; step++) {
            for (int j = 0; j < worm.joints(); j++) {
                worm.holdRestAngle(j, 0);
            }
            arena.step();
        }
        double start = worm.xPx(2);
        float speed = physics.scale().length(pxPerSecond);
        for (Body body = arena.world().getBodyList(); body != null; body = body.getNext()) {
            if (body.getType() == BodyType.DYNAMIC) {
                body.setLinearVelocity(new Vec2(speed, body.getLinearVelocity().y));
                body.setAngularVelocity(0f);
            }
        }
        for (int step = 0; step < 600; step++) {
            for (int j = 0; j < worm.joints(); j++) {
                worm.holdRestAngle(j, 0);
            }
            arena.step();
        }
        return worm.xPx(2) - start;
    }

    @Test
    void withoutBristlesAWormSlidesAsFarEitherWay() {
        PhysicsSettings smooth = SimulationFixtures.PHYSICS;

        double forwards = slide(smooth, PUSH_PX_PER_S);
        double backwards = slide(smooth, -PUSH_PX_PER_S);

        assertThat(forwards).isPositive();
        assertThat(-backwards / forwards).isBetween(0.9, 1.1);
    }

    @Test
    void bristlesOfTenStopASlideTowardsTheTailAboutTenTimesSooner() {
        PhysicsSettings bristled = SimulationFixtures.PHYSICS.withSetae(10);

        double forwards = slide(bristled, PUSH_PX_PER_S);
        double backwards = slide(bristled, -PUSH_PX_PER_S);

        // Sliding to a stop takes v² / (2 μ g): ten times the friction, a tenth of the way.
        assertThat(forwards).isCloseTo(slide(SimulationFixtures.PHYSICS, PUSH_PX_PER_S), org.assertj.core.api.Assertions.within(0.5));
        assertThat(forwards / -backwards).isBetween(6.0, 14.0);
    }

    @Test
    void theJointStrengthMultipliesTheSpringAndTheServosTorque() {
        PhysicsSettings physics = SimulationFixtures.PHYSICS.withJointStrength(2, false);

        assertThat(physics.withJoint(JointKind.ORIGINAL).drive()).isEqualTo(new RodSpring(1000, physics.timeStep()));
        assertThat(physics.withJoint(JointKind.REVOLUTE_SPRING).drive()).isEqualTo(new RevoluteSpring(1000));
        assertThat(physics.withJoint(JointKind.SERVO).drive())
                .isEqualTo(new Servo(physics.drives().get(Servo.GAIN), physics.drives().get(Servo.MAX_TORQUE) * 2));
    }

    @Test
    void scaledWithGravityAThreeTimesHeavierWorldHasAThreeTimesStrongerSpring() {
        PhysicsSettings heavy = SimulationFixtures.PHYSICS.withGravity(30).withJointStrength(1, true);

        assertThat(heavy.effectiveJointStrength()).isEqualTo(3.0);
        assertThat(heavy.withJoint(JointKind.ORIGINAL).drive()).isEqualTo(new RodSpring(1500, heavy.timeStep()));
    }

    @Test
    void strengthAndBristlesOfOneGiveTheSameBitsAsTheDefaults() {
        PhysicsSettings defaults = SimulationFixtures.PHYSICS;
        PhysicsSettings spelledOut = defaults.withSetae(1).withJointStrength(1, false).withJointStrength(1, true);

        for (var genome : SimulationFixtures.randomGenomes(3, 23)) {
            assertThat(Trial.evaluate(genome, spelledOut, Blueprint.ORIGINAL, 1500).fitness())
                    .isEqualTo(Trial.evaluate(genome, defaults, Blueprint.ORIGINAL, 1500).fitness());
        }
    }
}
