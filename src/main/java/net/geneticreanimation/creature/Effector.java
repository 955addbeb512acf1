package net.geneticreanimation.creature;

/**
 * The original's effector: each step a joint's rest angle moves towards the brain's target
 * angle by at most {@code maxRestAngleStep}. Whatever drives the joint then follows the rest
 * angle. Immutable.
 *
 * @param maxRestAngleStep how far the rest angle may move towards the target per step, rad
 */
public record Effector(double maxRestAngleStep) {
    /** The original's effector: the rest angle moves at most π/10 per physics step. */
    public static final Effector ORIGINAL = new Effector(Math.PI / 10);

    public Effector {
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
}
