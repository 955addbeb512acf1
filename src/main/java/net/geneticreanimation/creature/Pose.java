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

    /**
     * The length of gap i, px: the distance from the centre of segment i's front end to the
     * centre of segment i+1's back end (10 px when the worm lies straight at the start).
     */
    public double gapLengthPx(int gap) {
        return gapLengthPx(xPx[gap], yPx[gap], angle[gap], xPx[gap + 1], yPx[gap + 1], angle[gap + 1]);
    }

    /**
     * The gap between a segment at (x, y, angle) and the one in front of it at (nextX, nextY,
     * nextAngle), original pixels and angles: see {@link #gapLengthPx(int)}.
     */
    static double gapLengthPx(double x, double y, double angle, double nextX, double nextY, double nextAngle) {
        double half = BodyPlan.SEGMENT_WIDTH_PX / 2;
        double dx = (nextX - half * StrictMath.cos(nextAngle)) - (x + half * StrictMath.cos(angle));
        double dy = (nextY - half * StrictMath.sin(nextAngle)) - (y + half * StrictMath.sin(angle));
        return Math.sqrt(dx * dx + dy * dy);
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
