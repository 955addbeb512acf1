package net.geneticreanimation.creature;

import java.util.List;

/**
 * The kinds of input a brain can be given, by the name the {@code inputs} setting uses. Each
 * gives a fixed number of values for a body plan, scaled so that the brain's squashing
 * (tanh, which saturates beyond about ±2) still tells its values apart; docs/model.md gives
 * the reasons. {@link #HEIGHT} is the original's only input.
 */
public enum SensorKind {
    /** The original's: per joint i, y(segment i) − y(segment i+1) in pixels (y down); 10 px saturates. */
    HEIGHT("height"),
    /** Per joint i, the angle of segment i+1 relative to segment i, radians in (−π, π]. */
    ANGLES("angles"),
    /** Per segment, 1 while it touches the ground (or the wall), else 0. */
    CONTACT("contact"),
    /**
     * Two values: cos φ and sin φ of the body axis, the direction from the rear segment's centre
     * to the front one's, φ counter-clockwise from rightwards as seen on screen (so sin φ > 0
     * while the front is higher than the rear).
     */
    HEADING("heading"),
    /** One value: sin(2π · step / sine-period), a clock the brain can entrain to. */
    SINE("sine");

    /** Every kind, in declaration order. */
    public static final List<SensorKind> ALL = List.of(values());

    private final String key;

    SensorKind(String key) {
        this.key = key;
    }

    /** The name the {@code inputs} setting uses. */
    public String key() {
        return key;
    }

    /** How many values this kind gives for a body of {@code body}'s shape. */
    public int count(BodyPlan body) {
        return switch (this) {
            case HEIGHT, ANGLES -> body.joints();
            case CONTACT -> body.segments();
            case HEADING -> 2;
            case SINE -> 1;
        };
    }
}
