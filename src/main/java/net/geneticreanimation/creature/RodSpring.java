package net.geneticreanimation.creature;

import org.jbox2d.common.Rot;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.joints.DistanceJointDef;

/**
 * {@code joint=original}: the 2009 program's joint rebuilt in jbox2d. A rigid rod (a distance
 * joint) joins the centres of the two facing ends and pivots freely at both; nothing else
 * connects the parts, and they collide with each other. Once per step, before the solver, a
 * spring impulse turns the <em>rod</em> towards the rest angle relative to part A,
 * exactly as the original's "springy angle" joint did in its pre-step (see docs/model.md):
 *
 * <pre>
 * dp = p2 − p1, L = |dp|, u = dp / L, V = (cos(r + θ1), sin(r + θ1))
 * e  = asin(u × V)          P = e · k · dt / L          J = P · (u.y, −u.x)
 * A: v1 += J / m1,  ω1 += (dp × J) / I1      (the lever arm is the rod, not the anchor)
 * B: v2 −= J / m2,  ω2 −= (r2 × J) / I2
 * </pre>
 *
 * Part B hangs free on the rod's far end. The two lever arms differ, so the pair's
 * angular momentum is not conserved: the animal can turn itself in the air, as the original's
 * could. Under jbox2d's mirrored y every 2D cross product flips sign together with every angle,
 * so the formula holds as written in metres and jbox2d angles. The one deliberate difference:
 * the argument of asin is clamped to [−1, 1], where the original's float rounding could give
 * 1.0000001 and make the animal NaN.
 *
 * <p>Adding the impulse to the velocities just before {@code world.step} is the original's
 * pre-step: jbox2d adds gravity inside the step, there is no damping, and the impulse depends on
 * positions only. The worm starts straight with every rest angle 0, where the impulse is 0, so
 * the first step (which no command precedes) needs none. Immutable.
 *
 * @param stiffness the spring constant k, in the original's units kg·px²/s² per radian
 * @param timeStep  the fixed physics step dt, seconds
 */
public record RodSpring(double stiffness, double timeStep) implements JointDrive {
    public RodSpring {
        if (!(stiffness > 0.0) || !Double.isFinite(stiffness)) {
            throw new IllegalArgumentException("spring constant must be positive and finite, was " + stiffness);
        }
        if (!(timeStep > 0.0) || !Double.isFinite(timeStep)) {
            throw new IllegalArgumentException("time step must be positive and finite, was " + timeStep);
        }
    }

    @Override
    public DrivenJoint join(World world, Body partA, Body partB, Gap gap, PixelScale scale) {
        DistanceJointDef def = new DistanceJointDef();
        def.initialize(partA, partB, gap.endA(), gap.endB());
        def.frequencyHz = 0f;
        def.dampingRatio = 0f;
        def.collideConnected = true;
        world.createJoint(def);
        return new Rod(partA, partA.getLocalPoint(gap.endA()), partB, partB.getLocalPoint(gap.endB()),
                scale.torque(stiffness) * (float) timeStep, timeStep);
    }

    /** One gap's rod and spring; in float, as the original computed it. */
    private static final class Rod implements DrivenJoint {
        private final Body partA;
        private final Body partB;
        private final float anchorAX;
        private final float anchorAY;
        private final float anchorBX;
        private final float anchorBY;
        /** k · dt, N·m·s per radian. */
        private final float stiffnessTimesStep;
        /** k / L · the error of the step under way: the spring's torque on the rod times dt / L... see {@link #workJoules}. */
        private double lastTorqueImpulse;
        /** The rod's heading when the push under way was given, radians; NaN before the first. */
        private double lastHeading = Double.NaN;
        /** The work done so far, J: each step's |spring impulse × the rod's turn|. */
        private double work;

        private final double timeStep;

        Rod(Body partA, Vec2 anchorA, Body partB, Vec2 anchorB, float stiffnessTimesStep, double timeStep) {
            this.timeStep = timeStep;
            this.partA = partA;
            this.partB = partB;
            this.anchorAX = anchorA.x;
            this.anchorAY = anchorA.y;
            this.anchorBX = anchorB.x;
            this.anchorBY = anchorB.y;
            this.stiffnessTimesStep = stiffnessTimesStep;
        }

        @Override
        public void drive(double[] commands, int first) {
            double restAngle = commands[first];
            Rot q1 = partA.getTransform().q;
            Rot q2 = partB.getTransform().q;
            Vec2 c1 = partA.getPosition();
            Vec2 c2 = partB.getPosition();
            float r1x = q1.c * anchorAX - q1.s * anchorAY;
            float r1y = q1.s * anchorAX + q1.c * anchorAY;
            float r2x = q2.c * anchorBX - q2.s * anchorBY;
            float r2y = q2.s * anchorBX + q2.c * anchorBY;
            float dpx = (c2.x + r2x) - (c1.x + r1x);
            float dpy = (c2.y + r2y) - (c1.y + r1y);
            float length = (float) StrictMath.sqrt(dpx * dpx + dpy * dpy);
            if (!(length > 0f)) {
                return;
            }
            float ux = dpx / length;
            float uy = dpy / length;
            measure(dpx, dpy);
            double heading = restAngle + partA.getAngle();
            float vx = (float) StrictMath.cos(heading);
            float vy = (float) StrictMath.sin(heading);
            float sine = ux * vy - uy * vx;
            // The clamp: float rounding can push |u × V| just above 1, where asin is NaN.
            float error = (float) StrictMath.asin(Math.max(-1f, Math.min(1f, sine)));
            float push = error * stiffnessTimesStep / length;
            if (!Float.isFinite(push)) {
                return;
            }
            // The impulse's moment about the rod's end, N·m·s: push · L; over dt it is the spring's torque.
            lastTorqueImpulse = (double) push * length;
            float jx = push * uy;
            float jy = -push * ux;
            partA.m_linearVelocity.x += jx * partA.m_invMass;
            partA.m_linearVelocity.y += jy * partA.m_invMass;
            partA.m_angularVelocity += (dpx * jy - dpy * jx) * partA.m_invI;
            partB.m_linearVelocity.x -= jx * partB.m_invMass;
            partB.m_linearVelocity.y -= jy * partB.m_invMass;
            partB.m_angularVelocity -= (r2x * jy - r2y * jx) * partB.m_invI;
        }

        /**
         * Adds the work of the push under way: its torque (impulse moment / dt) times the rod's
         * turn over the step (in its heading from {@code dpx, dpy}), that is the spring's impulse
         * moment times the rod's turn over dt; so J = impulse moment × turn / dt.
         */
        private void measure(float dpx, float dpy) {
            double heading = StrictMath.atan2(dpy, dpx);
            if (!Double.isNaN(lastHeading)) {
                double turn = StrictMath.IEEEremainder(heading - lastHeading, 2 * Math.PI);
                double done = Math.abs(lastTorqueImpulse * turn) / timeStep;
                work += Double.isFinite(done) ? done : 0;
            }
            lastHeading = heading;
            lastTorqueImpulse = 0;
        }

        @Override
        public double workJoules() {
            return work;
        }
    }
}
