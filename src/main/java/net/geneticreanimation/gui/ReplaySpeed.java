package net.geneticreanimation.gui;

/**
 * How fast a replay is shown, as physics steps per displayed frame at 60 frames/s. 1x is the
 * original's pace: 8 steps per frame. The physics never changes with the speed; only how
 * many of its fixed steps pass between two pictures. Immutable.
 */
public enum ReplaySpeed {
    QUARTER("0.25x", 2),
    HALF("0.5x", 4),
    NORMAL("1x", 8),
    DOUBLE("2x", 16),
    QUADRUPLE("4x", 32),
    EIGHT("8x", 64),
    SIXTEEN("16x", 128),
    /** The newest step simulated so far: the replay as fast as the simulation runs. */
    FASTEST("max", Integer.MAX_VALUE);

    /** Frames per second of the viewer, the original's 60. */
    public static final int FRAMES_PER_SECOND = 60;

    private final String label;
    private final int stepsPerFrame;

    ReplaySpeed(String label, int stepsPerFrame) {
        this.label = label;
        this.stepsPerFrame = stepsPerFrame;
    }

    public int stepsPerFrame() {
        return stepsPerFrame;
    }

    /** The next faster speed, or this one if it is the fastest. */
    public ReplaySpeed faster() {
        return values()[Math.min(ordinal() + 1, values().length - 1)];
    }

    /** The next slower speed, or this one if it is the slowest. */
    public ReplaySpeed slower() {
        return values()[Math.max(ordinal() - 1, 0)];
    }

    @Override
    public String toString() {
        return label;
    }
}
