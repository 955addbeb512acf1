package net.geneticreanimation.creature;

/**
 * Where a creature's segments are at one instant, in the original's coordinates: centres in
 * pixels (y down), angles in the original's sense, and which segments touch the ground. Used
 * to draw a replay. Immutable.
 */
public record Pose(double[] xPx, double[] yPx, double[] angle, boolean[] touching) {
    public Pose {
        if (xPx.length != yPx.length || xPx.length != angle.length || xPx.length != touching.length) {
            throw new IllegalArgumentException("pose arrays differ in length");
        }
        xPx = xPx.clone();
        yPx = yPx.clone();
        angle = angle.clone();
        touching = touching.clone();
    }

    /** A pose with no segment touching the ground. */
    public Pose(double[] xPx, double[] yPx, double[] angle) {
        this(xPx, yPx, angle, new boolean[xPx.length]);
    }

    /** Whether segment i touches the ground (or the wall). */
    public boolean touches(int i) {
        return touching[i];
    }

    @Override
    public boolean[] touching() {
        return touching.clone();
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
