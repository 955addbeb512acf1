package net.geneticreanimation.creature;

/**
 * Where a creature's segments are at one instant, in the original's coordinates: centres in
 * pixels (y down) and angles in the original's sense. Used to draw a replay. Immutable.
 */
public record Pose(double[] xPx, double[] yPx, double[] angle) {
    public Pose {
        if (xPx.length != yPx.length || xPx.length != angle.length) {
            throw new IllegalArgumentException("pose arrays differ in length");
        }
        xPx = xPx.clone();
        yPx = yPx.clone();
        angle = angle.clone();
    }

    public int segments() {
        return xPx.length;
    }

    public double x(int i) {
        return xPx[i];
    }

    public double y(int i) {
        return yPx[i];
    }

    public double angle(int i) {
        return angle[i];
    }

    @Override
    public double[] xPx() {
        return xPx.clone();
    }

    @Override
    public double[] yPx() {
        return yPx.clone();
    }

    @Override
    public double[] angle() {
        return angle.clone();
    }
}
