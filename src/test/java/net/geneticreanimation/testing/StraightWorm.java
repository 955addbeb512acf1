package net.geneticreanimation.testing;

import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;

/** The original's worm lying straight at its start height, for drawing tests. */
public final class StraightWorm {
    private StraightWorm() {
    }

    /** Its pose at the start, moved {@code shiftXPx} to the right. */
    public static Pose poseAt(double shiftXPx) {
        double[] x = new double[BodyDefinition.WORM.partCount()];
        double[] y = new double[BodyDefinition.WORM.partCount()];
        double[] angle = new double[BodyDefinition.WORM.partCount()];
        for (int i = 0; i < BodyDefinition.WORM.partCount(); i++) {
            x[i] = BodyDefinition.segmentXPx(i) + shiftXPx;
            y[i] = BodyDefinition.WORM_Y_PX;
        }
        return new Pose(x, y, angle);
    }
}
