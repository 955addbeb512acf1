package net.geneticreanimation.sim;

import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyPlan;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Pose;

/**
 * A summary of how a worm moved, from its pose at every step, to name the gaits the original
 * report describes: <em>rolling</em> (the body turns over and over) and <em>hop-rolling</em>
 * (rolling with jumps, the whole worm in the air for part of the time).
 *
 * <p>Turns are the net rotation of the middle segment (segment n / 2 of n), in whole revolutions (positive is
 * clockwise on screen, which rolls the worm to the right). The worm is airborne in a step when
 * the lowest corner of every segment is more than {@link #CLEARANCE_PX} above the ground; a
 * jump's height is that lowest corner's clearance. The airborne share and the highest jump are
 * kept for the whole life and once more for the life after the first {@link #SETTLING_STEPS}
 * observed steps, which leaves out the start's drop (the worm starts 15 px above the ground).
 * Not thread-safe: feed it from one thread.
 *
 * @see #observe(Pose)
 */
public final class Gait {
    /**
     * How high above the ground a corner must be to count as off it, in original pixels: the
     * 2009 program's own measure. Model 2's boxes rest on the ground as the original's did;
     * model 1's skin holds them just under a pixel above it, still well below this
     * (docs/model.md, "The skin").
     */
    public static final double CLEARANCE_PX = 2.0;
    /**
     * A gap bent further than this (segment i+1's angle relative to segment i, either way) is
     * folded: near flat, the two segments lying on each other, as the 2009 program's worms fold
     * to curl up and roll. A bend of π is folded flat.
     */
    public static final double FOLDED_BEND = 2.6;
    /** Turns needed to call a gait rolling. */
    public static final double ROLLING_TURNS = 1.0;
    /**
     * How high a jump after the start must lift the whole worm to call a rolling gait
     * hop-rolling: the worm's own thickness, one segment height, in original pixels. Measured in
     * the 2009 program (docs/results.md, "The gaits"): its rollers never lift 20 px, but some rise more
     * than their own thickness after the start (13 and 19 px) while others stay within 7 px.
     */
    public static final double HOP_HEIGHT_PX = BodyPlan.SEGMENT_HEIGHT_PX;
    /** The start left out of the settled figures: the drop onto the ground is over well before. */
    public static final int SETTLING_STEPS = 300;
    /**
     * How far the original worm must travel, if it does not roll, to call it crawling: its
     * length, in original pixels. Other bodies use their own length.
     */
    public static final double CRAWLING_DISTANCE_PX = BodyPlan.ORIGINAL.lengthPx();
    /**
     * How far the gaps' lengths must swing (the median over the gaps of each one's 10th to 90th
     * percentile, after the start) for a crawl to be peristaltic, px. Set from the worms of
     * config/effectors-pilot.properties (docs/results.md, "The gaits").
     */
    public static final double PERISTALTIC_SWING_PX = 4.0;
    /** Every gait's name, in the order reports count them; a broken simulation is {@link Motion#FAILED}. */
    public static final List<String> NAMES = List.of("rolling", "hop-rolling", "peristaltic", "crawling", "twitching",
            Motion.FAILED);

    private final BodyDefinition body;
    private final boolean lengthsChange;
    private final LengthWaves waves;

    private int steps;
    private int airborneSteps;
    private double firstAngle = Double.NaN;
    private double lastAngle;
    private double firstCentreX;
    private double lastCentreX;
    private double highestJumpPx;
    private int settledSteps;
    private int settledAirborneSteps;
    private double settledHighestJumpPx;
    private double settledLargestBend;
    private long settledJointSteps;
    private long settledFoldedJointSteps;

    /** A summary for the original's worm. */
    public Gait() {
        this(BodyDefinition.WORM);
    }

    /** A summary for {@code body} whose joints only bend. */
    public Gait(BodyDefinition body) {
        this(body, false);
    }

    /**
     * A summary for {@code body} whose joints are {@code joint}'s where the body gives them no
     * drive of their own: only joints that {@link JointKind#changesLength() change length} can
     * make a peristaltic gait, since the gaps of the others change length only as they bend, a
     * wave of bending and not of length.
     */
    public Gait(BodyDefinition body, JointKind joint) {
        this(body, lengthsChange(body, joint));
    }

    private Gait(BodyDefinition body, boolean lengthsChange) {
        this.body = body;
        this.lengthsChange = lengthsChange;
        this.waves = new LengthWaves(body);
    }

    private static boolean lengthsChange(BodyDefinition body, JointKind joint) {
        for (int j = 0; j < body.jointCount(); j++) {
            if (body.driveOf(j, joint).changesLength()) {
                return true;
            }
        }
        return false;
    }

    /** Takes the pose after one more step. */
    public void observe(Pose pose) {
        double middleAngle = pose.angle(pose.parts() / 2);
        double centreX = 0;
        for (int i = 0; i < pose.parts(); i++) {
            centreX += pose.x(i) / pose.parts();
        }
        if (Double.isNaN(firstAngle)) {
            firstAngle = middleAngle;
            firstCentreX = centreX;
        }
        lastAngle = middleAngle;
        lastCentreX = centreX;
        double lowestClearance = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pose.parts(); i++) {
            BodyDefinition.Part part = body.part(i);
            double halfExtent = part.widthPx() / 2 * Math.abs(Math.sin(pose.angle(i)))
                    + part.heightPx() / 2 * Math.abs(Math.cos(pose.angle(i)));
            lowestClearance = Math.min(lowestClearance, PixelScale.GROUND_TOP_PX - (pose.y(i) + halfExtent));
        }
        steps++;
        boolean settled = steps > SETTLING_STEPS;
        if (settled) {
            settledSteps++;
            observeBends(pose);
            if (lengthsChange) {
                waves.observe(pose);
            }
        }
        if (lowestClearance > CLEARANCE_PX) {
            airborneSteps++;
            highestJumpPx = Math.max(highestJumpPx, lowestClearance);
            if (settled) {
                settledAirborneSteps++;
                settledHighestJumpPx = Math.max(settledHighestJumpPx, lowestClearance);
            }
        }
    }

    private void observeBends(Pose pose) {
        for (int j = 0; j < body.jointCount(); j++) {
            BodyDefinition.Joint joint = body.joint(j);
            double bend = Math.abs(Math.IEEEremainder(pose.angle(joint.partB()) - pose.angle(joint.partA()), 2 * Math.PI));
            settledLargestBend = Math.max(settledLargestBend, bend);
            settledJointSteps++;
            if (bend > FOLDED_BEND) {
                settledFoldedJointSteps++;
            }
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

    /** Share of the steps after the first {@link #SETTLING_STEPS} with the whole worm off the ground. */
    public double settledAirborneShare() {
        return settledSteps == 0 ? 0 : (double) settledAirborneSteps / settledSteps;
    }

    /** The largest gap between the worm and the ground after the first {@link #SETTLING_STEPS} steps, px. */
    public double settledHighestJumpPx() {
        return settledHighestJumpPx;
    }

    /** The largest bend of any gap after the first {@link #SETTLING_STEPS} steps, rad in [0, π]. */
    public double settledLargestBend() {
        return settledLargestBend;
    }

    /** Share of joint-steps after the first {@link #SETTLING_STEPS} steps bent past {@link #FOLDED_BEND}. */
    public double settledFoldedShare() {
        return settledJointSteps == 0 ? 0 : (double) settledFoldedJointSteps / settledJointSteps;
    }

    /** The median over the gaps of how far each gap's length swung after the start, px (see {@link LengthWaves}). */
    public double settledLengthSwingPx() {
        return waves.medianSwingPx();
    }

    /**
     * Whether after the start one wave of length ran the whole worm: the delay from each gap's
     * swings to the next gap's at least one step, the same way for every pair (see {@link LengthWaves}).
     */
    public boolean lengthWaveTravels() {
        return waves.travels();
    }

    /** The delays from each gap's swings to the next gap's, steps: positive runs tail to head. */
    public int[] lengthWaveLags() {
        return waves.lags();
    }

    /** How far the worm's centre moved to the right, in original pixels. */
    public double distancePx() {
        return lastCentreX - firstCentreX;
    }

    /**
     * "hop-rolling" (when a jump after the start lifted it at least {@link #HOP_HEIGHT_PX}) or
     * "rolling" when it turned over at least once; otherwise, when it still travelled its own
     * length forward, "peristaltic" if its joints change length and its gaps' lengths swung at least
     * {@link #PERISTALTIC_SWING_PX} in a wave running the whole worm, else "crawling"; else
     * "twitching" (spasmodic or stuck).
     */
    public String name() {
        if (Math.abs(turns()) < ROLLING_TURNS) {
            if (distancePx() < body.lengthPx()) {
                return "twitching";
            }
            return lengthsChange && settledLengthSwingPx() >= PERISTALTIC_SWING_PX && lengthWaveTravels()
                    ? "peristaltic" : "crawling";
        }
        return settledHighestJumpPx >= HOP_HEIGHT_PX ? "hop-rolling" : "rolling";
    }

    @Override
    public String toString() {
        String text = String.format(java.util.Locale.ROOT, "%s (%.1f turns, airborne %.0f%% of the time, highest jump "
                        + "%.0f px after step %d", name(), turns(), 100 * settledAirborneShare(), settledHighestJumpPx,
                SETTLING_STEPS);
        if (lengthsChange) {
            StringBuilder lags = new StringBuilder();
            for (int lag : lengthWaveLags()) {
                lags.append(lags.length() == 0 ? "" : " ").append(lag);
            }
            text += String.format(java.util.Locale.ROOT, "; gaps swing %.1f px, wave lags %s steps",
                    settledLengthSwingPx(), lags.length() == 0 ? "none" : lags);
        }
        return text + ")";
    }
}
