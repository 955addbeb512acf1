package net.geneticreanimation.sim;

import java.util.Locale;

/**
 * Whether a follower turns both ways: of the {@link Task#FOLLOW} targets of one life, how many
 * were on each side of the tracked part when they were placed, and how many of those it
 * reached, "reached" meaning that the tracked part came within half the target's starting
 * distance of it (along x) at some step before the target moved. Only targets held for a whole
 * period count: the last one, cut short by the end of the life, is left out. Watches a life
 * from outside (the target and the tracked part's x each step), so the fitness is untouched.
 * Not thread-safe: one per life.
 */
public final class FollowSides {
    /** A target is reached when the tracked part closes this share of its starting distance. */
    public static final double REACHED_SHARE = 0.5;

    private final int period;
    private final int[] targets = new int[2];
    private final int[] reached = new int[2];
    private double target = Double.NaN;
    private double startDistance;
    private double nearest;
    private int side;

    /** For a life whose target moves every {@code period} steps. */
    public FollowSides(int period) {
        if (period < 1) {
            throw new IllegalArgumentException("the period must be at least 1 step, was " + period);
        }
        this.period = period;
    }

    /**
     * After step {@code step} (0: the start, before any step): the tracked part at {@code trackedX}
     * and the target now at {@code targetX} (moved at the end of every period's last step).
     */
    public void observe(int step, double trackedX, double targetX) {
        if (Double.isNaN(target)) {
            aim(trackedX, targetX);
            return;
        }
        boolean moved = step > 0 && step % period == 0;
        // Before the move was made this step, the part stood here towards the old target.
        nearest = Math.min(nearest, Math.abs(target - trackedX));
        if (moved) {
            int s = side;
            targets[s]++;
            if (nearest <= (1 - REACHED_SHARE) * startDistance) {
                reached[s]++;
            }
            aim(trackedX, targetX);
        }
    }

    private void aim(double trackedX, double targetX) {
        target = targetX;
        startDistance = Math.abs(targetX - trackedX);
        nearest = startDistance;
        side = targetX > trackedX ? 1 : 0;
    }

    /** Whole periods whose target was left of the tracked part. */
    public int leftTargets() {
        return targets[0];
    }

    public int leftReached() {
        return reached[0];
    }

    /** Whole periods whose target was right of the tracked part. */
    public int rightTargets() {
        return targets[1];
    }

    public int rightReached() {
        return reached[1];
    }

    /** The share of left targets reached, NaN if there were none. */
    public double leftShare() {
        return targets[0] == 0 ? Double.NaN : (double) reached[0] / targets[0];
    }

    /** The share of right targets reached, NaN if there were none. */
    public double rightShare() {
        return targets[1] == 0 ? Double.NaN : (double) reached[1] / targets[1];
    }

    /** "left 3 of 7 (0.43), right 5 of 6 (0.83)". */
    @Override
    public String toString() {
        return String.format(Locale.ROOT, "left %d of %d (%s), right %d of %d (%s)", reached[0], targets[0],
                share(leftShare()), reached[1], targets[1], share(rightShare()));
    }

    private static String share(double share) {
        return Double.isNaN(share) ? "none" : String.format(Locale.ROOT, "%.2f", share);
    }
}
