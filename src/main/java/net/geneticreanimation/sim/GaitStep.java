package net.geneticreanimation.sim;

import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Terrain;

/**
 * What one step shows the gait analysis, worked out once and read by every {@link GaitMeasure}.
 * Package-private and not copied: {@link Gait} builds one per step and hands it to its tallies.
 *
 * @param pose        the pose after the step
 * @param clearances  each part's lowest corner's height above the highest ground under it, px
 * @param lowest      the least of {@code clearances}
 * @param bends       each gap's bend, part B's angle relative to part A's, either way, rad in [0, π]
 * @param feetOn      which of the {@linkplain Gait#feet feet} are on the ground: bit f is foot f
 * @param wasAirborne whether the whole body was off the ground in the step before
 */
record GaitStep(Pose pose, double[] clearances, double lowest, double[] bends, int feetOn, boolean wasAirborne) {
    /** Whether the whole body is off the ground: every part more than {@link Gait#CLEARANCE_PX} above it. */
    boolean airborne() {
        return lowest > Gait.CLEARANCE_PX;
    }

    /** Whether foot f is on the ground. */
    boolean footOn(int f) {
        return (feetOn & 1 << f) != 0;
    }

    /** The mean of the parts' x, px. */
    double centreXPx() {
        double centreX = 0;
        for (int i = 0; i < pose.parts(); i++) {
            centreX += pose.x(i) / pose.parts();
        }
        return centreX;
    }

    /** Each gap's bend in {@code pose}, rad in [0, π]. */
    static double[] bends(BodyDefinition body, Pose pose) {
        double[] bends = new double[body.jointCount()];
        for (int j = 0; j < bends.length; j++) {
            BodyDefinition.Joint joint = body.joint(j);
            bends[j] = Math.abs(Math.IEEEremainder(pose.angle(joint.partB()) - pose.angle(joint.partA()), 2 * Math.PI));
        }
        return bends;
    }

    /** How far part i's lowest corner is above the highest ground under it in {@code pose}, px (negative: below it). */
    static double clearancePx(BodyDefinition body, Terrain ground, int i, Pose pose) {
        BodyDefinition.Part part = body.part(i);
        double halfExtent = part.verticalHalfExtentPx(pose.angle(i));
        double groundY = ground.isFlat() ? PixelScale.GROUND_TOP_PX : ground.highestYPx(
                pose.x(i) - part.widthPx() / 2 * Math.abs(Math.cos(pose.angle(i)))
                        - part.heightPx() / 2 * Math.abs(Math.sin(pose.angle(i))),
                pose.x(i) + part.widthPx() / 2 * Math.abs(Math.cos(pose.angle(i)))
                        + part.heightPx() / 2 * Math.abs(Math.sin(pose.angle(i))));
        return groundY - (pose.y(i) + halfExtent);
    }
}
