package net.geneticreanimation.sim;

import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Worm;

/**
 * A summary of how a worm moved, from its pose at every step, to name the gaits the original
 * report describes: <em>rolling</em> (the body turns over and over) and <em>hop-rolling</em>
 * (rolling with jumps, the whole worm in the air for part of the time).
 *
 * <p>Turns are the net rotation of the middle segment, in whole revolutions (positive is
 * clockwise on screen, which rolls the worm to the right). The worm is airborne in a step when
 * the lowest corner of every segment is more than {@link #CLEARANCE_PX} above the ground.
 * Not thread-safe: feed it from one thread.
 *
 * @see #observe(Pose)
 */
public final class Gait {
    /** How high above the ground a corner must be to count as off it, in original pixels. */
    public static final double CLEARANCE_PX = 1.0;
    /** Turns needed to call a gait rolling. */
    public static final double ROLLING_TURNS = 1.0;
    /** Share of airborne steps needed to call a rolling gait hop-rolling. */
    public static final double HOPPING_SHARE = 0.05;

    private int steps;
    private int airborneSteps;
    private double firstAngle = Double.NaN;
    private double lastAngle;
    private double highestJumpPx;

    /** Takes the pose after one more step. */
    public void observe(Pose pose) {
        double middleAngle = pose.angle(Worm.SEGMENTS / 2);
        if (Double.isNaN(firstAngle)) {
            firstAngle = middleAngle;
        }
        lastAngle = middleAngle;
        double lowestClearance = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pose.segments(); i++) {
            double halfExtent = Worm.SEGMENT_WIDTH_PX / 2 * Math.abs(Math.sin(pose.angle(i)))
                    + Worm.SEGMENT_HEIGHT_PX / 2 * Math.abs(Math.cos(pose.angle(i)));
            lowestClearance = Math.min(lowestClearance, PixelScale.GROUND_TOP_PX - (pose.y(i) + halfExtent));
        }
        steps++;
        if (lowestClearance > CLEARANCE_PX) {
            airborneSteps++;
            highestJumpPx = Math.max(highestJumpPx, lowestClearance);
        }
    }

    /** Net revolutions of the middle segment so far. */
    public double turns() {
        return Double.isNaN(firstAngle) ? 0 : (lastAngle - firstAngle) / (2 * Math.PI);
    }

    /** Share of observed steps with the whole worm off the ground. */
    public double airborneShare() {
        return steps == 0 ? 0 : (double) airborneSteps / steps;
    }

    /** The largest gap between the worm and the ground, in original pixels. */
    public double highestJumpPx() {
        return highestJumpPx;
    }

    /** "hop-rolling", "rolling", or "other" (crawling, twitching or stuck). */
    public String name() {
        if (Math.abs(turns()) < ROLLING_TURNS) {
            return "other";
        }
        return airborneShare() >= HOPPING_SHARE ? "hop-rolling" : "rolling";
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "%s (%.1f turns, airborne %.0f%% of the time, highest jump %.0f px)",
                name(), turns(), 100 * airborneShare(), highestJumpPx);
    }
}
