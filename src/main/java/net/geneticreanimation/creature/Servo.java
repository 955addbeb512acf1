package net.geneticreanimation.creature;

import java.util.List;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;

/**
 * {@code joint=servo}: a revolute joint at the middle of the gap whose motor is a servo on the
 * angle between the two parts: the motor speed is {@code gain × (rest − angle)}, with the
 * torque capped at {@code maxTorque}. The connected parts do not collide. Stiffer and
 * stronger than the original's spring, and like every pair of equal and opposite torques it
 * conserves the animal's angular momentum. Immutable.
 *
 * @param gain      motor speed per radian of error, 1/s
 * @param maxTorque torque cap, in the original's units kg·px²/s² (scale-free)
 */
public record Servo(double gain, double maxTorque) implements JointDrive {
    /** The {@code servo-gain} setting: {@link #gain}. */
    public static final DriveParameter GAIN = new DriveParameter("servo-gain", 0.01, 1000, "5", "PER_S",
            "joint=servo only: motor speed = gain x (rest angle - joint angle), in 1/s.", false, true);
    /**
     * The {@code servo-max-torque} setting: {@link #maxTorque} before the joint strength. Its
     * largest value, about 13 times the original spring's strongest push (785), is the one
     * measured stable over the corners of the allowed ranges (docs/reliability.md).
     */
    public static final DriveParameter MAX_TORQUE = new DriveParameter("servo-max-torque", 0.01, 1.0e4,
            "785.3981633974483", "TORQUE", "joint=servo only: torque cap in kg px^2/s^2: the original spring "
            + "(constant 500) at its largest push, 500 x pi/2.", true, true);
    /** What the servo takes from the settings. */
    public static final List<DriveParameter> PARAMETERS = List.of(GAIN, MAX_TORQUE);

    public Servo {
        if (!(gain > 0.0) || !Double.isFinite(gain)) {
            throw new IllegalArgumentException("servo gain must be positive and finite, was " + gain);
        }
        if (!(maxTorque > 0.0) || !Double.isFinite(maxTorque)) {
            throw new IllegalArgumentException("servo torque must be positive and finite, was " + maxTorque);
        }
    }

    /** The servo of {@code settings}, its torque cap times {@code strength}. */
    static Servo of(DriveSettings settings, double strength, double timeStep) {
        return new Servo(settings.get(GAIN), settings.get(MAX_TORQUE) * strength);
    }

    @Override
    public DrivenJoint join(World world, Body partA, Body partB, Gap gap, PixelScale scale) {
        RevoluteJointDef def = new RevoluteJointDef();
        def.initialize(partA, partB, gap.middle());
        gap.limits().ifPresent(limits -> {
            def.enableLimit = true;
            def.lowerAngle = limits.lower();
            def.upperAngle = limits.upper();
        });
        def.enableMotor = true;
        def.maxMotorTorque = scale.torque(maxTorque);
        def.motorSpeed = 0f;
        RevoluteJoint joint = (RevoluteJoint) world.createJoint(def);
        MotorWork work = new MotorWork(joint);
        return new DrivenJoint() {
            @Override
            public void drive(double[] commands, int first) {
                work.add();
                joint.setMotorSpeed(motorSpeed(commands[first], joint.getJointAngle()));
            }

            @Override
            public double workJoules() {
                return work.joules();
            }
        };
    }

    /** The motor speed that drives {@code angle} towards {@code rest}; 0 if anything is not finite. */
    public float motorSpeed(double rest, double angle) {
        double speed = gain * (rest - angle);
        // A NaN would pass any comparison-based clamp and jam the solver: refuse it here.
        return Double.isFinite(speed) ? (float) speed : 0f;
    }
}
