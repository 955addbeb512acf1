package net.geneticreanimation.creature;

/**
 * How a joint motor follows its rest angle: the motor speed is {@code gain × (rest − angle)},
 * with the torque capped at {@code maxTorque}. This stands in for the original's "springy
 * angle" joint, which pushed with a torque of 500 × (angle error) (capped at the error of
 * π/2 that its arcsine saturates at), in kg·px²/s². Immutable.
 *
 * @param gain             motor speed per radian of error, 1/s
 * @param maxTorque        torque cap, in the original's units kg·px²/s² (scale-free)
 * @param maxRestAngleStep how far the rest angle may move towards the brain's target per step, rad
 */
public record Servo(double gain, double maxTorque, double maxRestAngleStep) {
    /** The original's effector: the rest angle moves at most π/10 per physics step. */
    public static final double ORIGINAL_REST_ANGLE_STEP = Math.PI / 10;

    public Servo {
        if (!(gain > 0.0) || !Double.isFinite(gain)) {
            throw new IllegalArgumentException("servo gain must be positive and finite, was " + gain);
        }
        if (!(maxTorque > 0.0) || !Double.isFinite(maxTorque)) {
            throw new IllegalArgumentException("servo torque must be positive and finite, was " + maxTorque);
        }
        if (!(maxRestAngleStep > 0.0) || !Double.isFinite(maxRestAngleStep)) {
            throw new IllegalArgumentException("rest angle step must be positive and finite, was " + maxRestAngleStep);
        }
    }

    /** The rest angle after one step towards {@code target}. */
    public double nextRestAngle(double rest, double target) {
        double delta = target - rest;
        if (delta > maxRestAngleStep) {
            return rest + maxRestAngleStep;
        }
        if (delta < -maxRestAngleStep) {
            return rest - maxRestAngleStep;
        }
        return target;
    }

    /** The motor speed that drives {@code angle} towards {@code rest}; 0 if anything is not finite. */
    public float motorSpeed(double rest, double angle) {
        double speed = gain * (rest - angle);
        // A NaN would pass any comparison-based clamp and jam the solver: refuse it here.
        return Double.isFinite(speed) ? (float) speed : 0f;
    }
}
