package net.geneticreanimation.creature;

import net.geneticreanimation.base.Parameter;

/**
 * The shape of a worm: how many segments. Every segment is the original's 20 x 10 px box of
 * mass 1, and segment i's centre starts at x = {@link #SPACING_PX} · i + {@link #FIRST_X_PX},
 * y = {@link #START_Y_PX} (the original's spacing, 10 px gaps, 20 px above the ground).
 * Neighbours are joined across each gap, so there are {@code segments - 1} joints, joint i
 * between segments i and i+1. The rightmost segment is the front: its displacement is the
 * fitness, and it gets the original's kick-off spin. The original is {@link #ORIGINAL}, five
 * segments. Immutable.
 *
 * @param segments how many segments, {@link #MIN_SEGMENTS}..{@link #MAX_SEGMENTS}
 */
public record BodyPlan(int segments) {
    /** Fewer than two segments have no joint to move with. */
    public static final int MIN_SEGMENTS = 2;
    /**
     * Twelve segments at the original's spacing put the front one's centre at x = -30 px; see
     * docs/results.md for what was measured from 2 to 12.
     */
    public static final int MAX_SEGMENTS = 12;
    public static final double SEGMENT_WIDTH_PX = 20;
    public static final double SEGMENT_HEIGHT_PX = 10;
    public static final double SEGMENT_MASS_KG = 1;
    /** Distance between neighbouring centres: 10 px gaps between 20 px segments. */
    public static final double SPACING_PX = 30;
    public static final double FIRST_X_PX = -360;
    public static final double START_Y_PX = 170;
    /** The original kicks the worm off by spinning its front segment. */
    public static final double KICK_OFF_ANGULAR_VELOCITY = 0.5;

    public static final Parameter SEGMENTS = Parameter.whole("segments", MIN_SEGMENTS, MAX_SEGMENTS, "5", "N",
            "Segments of the worm (body=worm), each 20 x 10 px, 30 px apart; the rightmost is the front, whose "
            + "travel is the fitness. The original's worm has 5.");
    /** The original's worm: five segments. */
    public static final BodyPlan ORIGINAL = new BodyPlan(5);

    public BodyPlan {
        SEGMENTS.check(segments);
    }

    /** Joints, one per gap: joint i joins segments i and i+1. */
    public int joints() {
        return segments - 1;
    }

    /** The segment whose displacement is the fitness: the rightmost, the front. */
    public int tracked() {
        return segments - 1;
    }

    /** x of segment i's centre at the start, in original pixels. */
    public static double startXPx(int i) {
        return SPACING_PX * i + FIRST_X_PX;
    }

    /** Length of the worm lying straight, from the back of segment 0 to the front of the last, px. */
    public double lengthPx() {
        return SPACING_PX * (segments - 1) + SEGMENT_WIDTH_PX;
    }
}
