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
public record Gap(Vec2 endA, Vec2 middle, Vec2 endB, Vec2 axis, Optional<Limits> limits,
                  double[] endAInPartPx, double[] axisInPart) {
    /** Angle limits in jbox2d's sense (counter-clockwise), radians: lower < upper. */
    public record Limits(float lower, float upper) {
    }

    public Gap {
        endA = endA.clone();
        middle = middle.clone();
        endB = endB.clone();
        axis = axis.clone();
        endAInPartPx = endAInPartPx.clone();
        axisInPart = axisInPart.clone();
    }

    /** Part A's end in part A's own frame, px (y down): a worm's (10, 0), half a segment ahead of its centre. */
    @Override
    public double[] endAInPartPx() {
        return endAInPartPx.clone();
    }

    /** The axis in part A's own frame, px sense (y down): a worm's (1, 0). */
    @Override
    public double[] axisInPart() {
        return axisInPart.clone();
    }

    @Override
    public Vec2 endA() {
        return endA.clone();
    }

    @Override
    public Vec2 middle() {
        return middle.clone();
    }

    @Override
    public Vec2 endB() {
        return endB.clone();
    }

    @Override
    public Vec2 axis() {
        return axis.clone();
    }
}
