package net.geneticreanimation.creature;

import java.util.Optional;
import org.jbox2d.common.Vec2;

/**
 * Where the gap between two joined parts is when its joint is built, in world metres: the point
 * of part A's outline nearest the joint's point, the joint's point itself, the point of part B's
 * outline nearest it, the unit direction from A's end to B's end (a worm's: straight ahead,
 * (1, 0)), the angle limits of a drive that has them, in jbox2d's sense, and A's end and the
 * axis in A's own frame, in pixels, for drives that anchor along the axis (the muscles). Computed from the
 * body's pixels, not from the rounded ends, so that a worm's servo pivot keeps its bits.
 * Immutable: the vectors are copied.
 */
public record Gap(Vec2 leftEnd, Vec2 middle, Vec2 rightEnd, Vec2 axis, Optional<Limits> limits,
                  double[] leftEndInPartPx, double[] axisInPart) {
    /** Angle limits in jbox2d's sense (counter-clockwise), radians: lower < upper. */
    public record Limits(float lower, float upper) {
    }

    public Gap {
        leftEnd = leftEnd.clone();
        middle = middle.clone();
        rightEnd = rightEnd.clone();
        axis = axis.clone();
        leftEndInPartPx = leftEndInPartPx.clone();
        axisInPart = axisInPart.clone();
    }

    /** Part A's end in part A's own frame, px (y down): a worm's (10, 0), half a segment ahead of its centre. */
    @Override
    public double[] leftEndInPartPx() {
        return leftEndInPartPx.clone();
    }

    /** The axis in part A's own frame, px sense (y down): a worm's (1, 0). */
    @Override
    public double[] axisInPart() {
        return axisInPart.clone();
    }

    @Override
    public Vec2 leftEnd() {
        return leftEnd.clone();
    }

    @Override
    public Vec2 middle() {
        return middle.clone();
    }

    @Override
    public Vec2 rightEnd() {
        return rightEnd.clone();
    }

    @Override
    public Vec2 axis() {
        return axis.clone();
    }
}
