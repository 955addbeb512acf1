package net.geneticreanimation.creature;

/**
 * Where a creature's parts are at one instant, in the original's coordinates: centres in
 * pixels (y down), angles in the original's sense, and which parts touch the ground. Used
 * to draw a replay; which parts its joints join is its body's ({@link BodyDefinition}). Immutable.
 */
public record Pose(double[] xPx, double[] yPx, double[] angle, boolean[] touching) implements SensedBody {
    public Pose {
        if (xPx.length != yPx.length || xPx.length != angle.length || xPx.length != touching.length) {
            throw new IllegalArgumentException("pose arrays differ in length");
        }
        xPx = xPx.clone();
        yPx = yPx.clone();
        angle = angle.clone();
        touching = touching.clone();
    }

    /** A pose with no part touching the ground. */
    public Pose(double[] xPx, double[] yPx, double[] angle) {
        this(xPx, yPx, angle, new boolean[xPx.length]);
    }

    /** Whether part i touches the ground (or the wall). */
    public boolean touches(int i) {
        return touching[i];
    }

    @Override
    public boolean[] touching() {
        return touching.clone();
    }

    @Override
    public int parts() {
        return xPx.length;
    }

    @Override
    public double xPx(int i) {
        return xPx[i];
    }

    @Override
    public double yPx(int i) {
        return yPx[i];
    }

    @Override
    public boolean touchesGround(int i) {
        return touching[i];
    }

    public double x(int i) {
        return xPx[i];
    }

    public double y(int i) {
        return yPx[i];
    }

    @Override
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
