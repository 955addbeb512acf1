package net.geneticreanimation.creature;

import org.jbox2d.dynamics.joints.RevoluteJoint;

/**
 * The work a revolute joint's motor has done: after each step, the motor's impulse of that step
 * (its torque × dt) times the joint's angular speed, in absolute value, so torque × angular
 * speed × dt. Reads the joint only. Not thread-safe: it belongs to one joint.
 */
final class MotorWork {
    private final RevoluteJoint joint;
    private double joules;

    MotorWork(RevoluteJoint joint) {
        this.joint = joint;
    }

    /** Adds the step just taken. */
    void add() {
        double done = Math.abs((double) joint.getMotorTorque(1f) * joint.getJointSpeed());
        joules += Double.isFinite(done) ? done : 0;
    }

    double joules() {
        return joules;
    }
}
