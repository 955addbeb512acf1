package net.geneticreanimation.creature;

/**
 * The one conversion between the original's units and jbox2d's.
 *
 * <p>The original works in pixels with y growing downwards; jbox2d works in metres with y
 * growing upwards. A length of one original pixel is {@code metresPerPixel} metres; heights
 * are measured from the top of the original's ground (y = 190 px), which becomes y = 0 m; and
 * since flipping y mirrors the plane, an angle (or angular velocity) in the original is the
 * negative of the same angle here. Immutable and thread-safe.
 */
public record PixelScale(double metresPerPixel) {
    /** y of the top of the original's ground, in original pixels. */
    public static final double GROUND_TOP_PX = 190.0;

    public PixelScale {
        if (!(metresPerPixel > 0.0) || !Double.isFinite(metresPerPixel)) {
            throw new IllegalArgumentException("metres per pixel must be positive and finite, was " + metresPerPixel);
        }
    }

    /** A length in original pixels, in metres. */
    public float length(double pixels) {
        return (float) (pixels * metresPerPixel);
    }

    /** An original x, in metres. */
    public float x(double xPx) {
        return (float) (xPx * metresPerPixel);
    }

    /** An original y (downwards, px), as a jbox2d y (upwards, metres above the ground top). */
    public float y(double yPx) {
        return (float) ((GROUND_TOP_PX - yPx) * metresPerPixel);
    }

    /** A jbox2d x, in original pixels. */
    public double xPx(float xMetres) {
        return xMetres / metresPerPixel;
    }

    /** A jbox2d y, as an original y in pixels (downwards). */
    public double yPx(float yMetres) {
        return GROUND_TOP_PX - yMetres / metresPerPixel;
    }

    /** An angle of the original as a jbox2d angle, or back: the y flip mirrors rotations. */
    public static double mirrorAngle(double radians) {
        return -radians;
    }

    /** An acceleration in px/s², in m/s². */
    public float acceleration(double pxPerSecondSquared) {
        return (float) (pxPerSecondSquared * metresPerPixel);
    }

    /** A force in the original's units (kg·px/s²), in newtons. */
    public float force(double kgPxPerSecondSquared) {
        return (float) (kgPxPerSecondSquared * metresPerPixel);
    }

    /** A torque in the original's units (kg·px²/s²), in N·m: it scales with length squared. */
    public float torque(double kgPxSquaredPerSecondSquared) {
        return (float) (kgPxSquaredPerSecondSquared * metresPerPixel * metresPerPixel);
    }
}
