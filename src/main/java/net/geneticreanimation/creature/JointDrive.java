package net.geneticreanimation.creature;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.World;

/**
 * How the gap between two neighbouring segments is joined and how its joint follows the rest
 * angle the effector sets. A drive is an immutable description; {@link #join} builds one gap's
 * joint into a world and returns the {@link DrivenJoint} that the worm commands once per step,
 * after the brain has acted and before the next physics step.
 *
 * <p>Angles here are jbox2d's (counter-clockwise positive, the mirror of the original's);
 * lengths are metres.
 */
public sealed interface JointDrive permits RodSpring, Servo, RevoluteSpring {
    /**
     * The original's spring constant, in its units kg·px²/s² per radian (a torque per radian of
     * error): scale it with {@link PixelScale#torque}.
     */
    double ORIGINAL_SPRING_CONSTANT = 500;

    /**
     * Joins {@code left} (segment i) to {@code right} (segment i+1) across {@code gap} in
     * {@code world}.
     */
    DrivenJoint join(World world, Body left, Body right, Gap gap, PixelScale scale);

    /**
     * The drive of this kind, with the servo's gain and torque cap (used by {@link JointKind#SERVO}
     * only), and its strength (the spring constant or the torque cap) times {@code strength}.
     */
    static JointDrive of(JointKind kind, double servoGain, double servoMaxTorque, double strength, double timeStep) {
        return switch (kind) {
            case ORIGINAL -> new RodSpring(ORIGINAL_SPRING_CONSTANT * strength, timeStep);
            case SERVO -> new Servo(servoGain, servoMaxTorque * strength);
            case REVOLUTE_SPRING -> new RevoluteSpring(ORIGINAL_SPRING_CONSTANT * strength);
        };
    }
}
