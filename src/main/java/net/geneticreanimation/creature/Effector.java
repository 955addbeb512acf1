package net.geneticreanimation.creature;

/**
 * The original's effector: each step a joint's command (its rest angle; a muscle's rest
 * length) moves towards the brain's target by at most {@code maxStep}. Whatever drives the
 * joint then follows the command. Immutable.
 *
 * @param maxStep how far the command may move towards the target per step (rad for an angle)
 */
public record Effector(double maxStep) {
    /** The original's effector: the rest angle moves at most π/10 per physics step. */
    public static final Effector ORIGINAL = new Effector(Math.PI / 10);

    public Effector {
        if (!(maxStep > 0.0) || !Double.isFinite(maxStep)) {
            throw new IllegalArgumentException("effector step must be positive and finite, was " + maxStep);
        }
    }

    /** The command after one step from {@code command} towards {@code target}. */
    public double next(double command, double target) {
        double delta = target - command;
        if (delta > maxStep) {
            return command + maxStep;
        }
        if (delta < -maxStep) {
            return command - maxStep;
        }
        return target;
    }
}
