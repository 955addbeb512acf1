package net.geneticreanimation.creature;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.RevoluteJoint;
import org.jbox2d.dynamics.joints.RevoluteJointDef;

/**
 * {@code joint=revolute-spring}: a revolute joint at the middle of the gap (so the 10 px gap is
 * kept) whose motor is used as the original's spring. Each step the motor's target speed is set
 * far beyond any speed a joint reaches, towards the rest angle, and its torque cap to
 * {@code k · |asin(sin(rest − angle))|}: the motor then pushes with exactly that torque, the
 * torque of the original's spring for that error (weak near a half turn, as its asin was). The
 * connected parts collide, as the original's did. Equal and opposite torques on the two
 * parts conserve the animal's angular momentum, which the original's joint did not: this is the
 * closest a revolute motor comes to it. Immutable.
 *
 * @param stiffness the spring constant k, in the original's units kg·px²/s² per radian
 */
public record RevoluteSpring(double stiffness) implements JointDrive {
    /**
     * The motor's target speed, rad/s: far above what a joint reaches (jbox2d turns a body at
     * most π/2 per step, 94 rad/s at 1/60 s), so the torque cap alone sets the push.
     */
    public static final float TARGET_SPEED = 1000f;

    public RevoluteSpring {
        if (!(stiffness > 0.0) || !Double.isFinite(stiffness)) {
            throw new IllegalArgumentException("spring constant must be positive and finite, was " + stiffness);
        }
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
        def.maxMotorTorque = 0f;
        def.motorSpeed = 0f;
        def.collideConnected = true;
        RevoluteJoint joint = (RevoluteJoint) world.createJoint(def);
        float k = scale.torque(stiffness);
        MotorWork work = new MotorWork(joint);
        return new DrivenJoint() {
            @Override
            public double workJoules() {
                return work.joules();
            }

            @Override
            public void drive(double[] commands, int first) {
            work.add();
            double restAngle = commands[first];
            double error = StrictMath.asin(StrictMath.sin(restAngle - joint.getJointAngle()));
            float torque = (float) (k * Math.abs(error));
            if (!Float.isFinite(torque)) {
                joint.setMaxMotorTorque(0f);
                joint.setMotorSpeed(0f);
                return;
            }
            joint.setMaxMotorTorque(torque);
            joint.setMotorSpeed(error > 0 ? TARGET_SPEED : error < 0 ? -TARGET_SPEED : 0f);
            }
        };
    }
}
