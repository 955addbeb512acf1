package net.geneticreanimation.creature;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;

/**
 * {@code joint=servo}: a revolute joint at the middle of the gap whose motor is a servo on the
 * angle between the two segments: the motor speed is {@code gain × (rest − angle)}, with the
 * torque capped at {@code maxTorque}. The connected segments do not collide. Stiffer and
 * stronger than the original's spring, and like every pair of equal and opposite torques it
 * conserves the worm's angular momentum. Immutable.
 *
 * @param gain      motor speed per radian of error, 1/s
 * @param maxTorque torque cap, in the original's units kg·px²/s² (scale-free)
 */
public record Servo(double gain, double maxTorque) implements JointDrive {
    public Servo {
        if (!(gain > 0.0) || !Double.isFinite(gain)) {
            throw new IllegalArgumentException("servo gain must be positive and finite, was " + gain);
        }
        if (!(maxTorque > 0.0) || !Double.isFinite(maxTorque)) {
            throw new IllegalArgumentException("servo torque must be positive and finite, was " + maxTorque);
        }
    }

    @Override
    public DrivenJoint join(World world, Body left, Body right, Gap gap, PixelScale scale) {
        RevoluteJointDef def = new RevoluteJointDef();
        def.initialize(left, right, gap.middle());
        def.enableMotor = true;
        def.maxMotorTorque = scale.torque(maxTorque);
        def.motorSpeed = 0f;
        RevoluteJoint joint = (RevoluteJoint) world.createJoint(def);
        return (commands, first) -> joint.setMotorSpeed(motorSpeed(commands[first], joint.getJointAngle()));
    }

    /** The motor speed that drives {@code angle} towards {@code rest}; 0 if anything is not finite. */
    public float motorSpeed(double rest, double angle) {
        double speed = gain * (rest - angle);
        // A NaN would pass any comparison-based clamp and jam the solver: refuse it here.
        return Double.isFinite(speed) ? (float) speed : 0f;
    }
}
