package net.geneticreanimation.testing;

import net.geneticreanimation.creature.BodyPlan;
import net.geneticreanimation.creature.Pose;

/** The original's worm lying straight at its start height, for drawing tests. */
public final class StraightWorm {
    private StraightWorm() {
    }

    /** Its pose at the start, moved {@code shiftXPx} to the right. */
    public static Pose poseAt(double shiftXPx) {
        double[] x = new double[BodyPlan.ORIGINAL.segments()];
        double[] y = new double[BodyPlan.ORIGINAL.segments()];
        double[] angle = new double[BodyPlan.ORIGINAL.segments()];
        for (int i = 0; i < BodyPlan.ORIGINAL.segments(); i++) {
            x[i] = BodyPlan.startXPx(i) + shiftXPx;
            y[i] = BodyPlan.START_Y_PX;
        }
        return new Pose(x, y, angle);
    }
}
