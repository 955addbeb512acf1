package net.geneticreanimation.creature;

import org.jbox2d.common.Vec2;

/**
 * Where a gap between two neighbouring segments is when its joint is built, in world metres:
 * the centre of the left segment's facing end, the centre of the right segment's facing end,
 * and the point midway between them (computed from the original's pixels, not from the two
 * rounded ends, so that the servo's pivot keeps its bits). Immutable: the vectors are copied.
 */
public record Gap(Vec2 leftEnd, Vec2 middle, Vec2 rightEnd) {
    public Gap {
        leftEnd = leftEnd.clone();
        middle = middle.clone();
        rightEnd = rightEnd.clone();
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
}
