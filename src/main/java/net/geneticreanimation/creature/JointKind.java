package net.geneticreanimation.creature;

/**
 * The ways a gap between two segments can be joined and driven, by the name the {@code joint}
 * setting gives them. See {@link JointDrive} for what each one computes.
 */
public enum JointKind {
    /** The 2009 program's mechanism: a 10 px rod plus a spring impulse that turns the rod ({@link RodSpring}). */
    ORIGINAL("original"),
    /** A revolute joint whose motor is a stiff servo on the angle between the segments ({@link Servo}). */
    SERVO("servo"),
    /** A revolute joint whose motor pushes with the original spring's torque ({@link RevoluteSpring}). */
    REVOLUTE_SPRING("revolute-spring"),
    /**
     * Two muscles per gap, along the top and the bottom edge, each a bounded spring-damper
     * towards a rest length its own brain output sets ({@link Muscle}): two outputs per gap.
     */
    MUSCLE("muscle", 2, true);

    private final String key;
    private final int outputsPerGap;
    private final boolean changesLength;

    JointKind(String key) {
        this(key, 1, false);
    }

    JointKind(String key, int outputsPerGap, boolean changesLength) {
        this.key = key;
        this.outputsPerGap = outputsPerGap;
        this.changesLength = changesLength;
    }

    /**
     * Whether the brain can change a gap's length, not only its bend: the muscles can; the rod
     * keeps its 10 px, and a revolute joint's gap shortens only as it bends.
     */
    public boolean changesLength() {
        return changesLength;
    }

    /** How many brain outputs drive one gap: 1 (a rest angle), or 2 for the muscles (two rest lengths). */
    public int outputsPerGap() {
        return outputsPerGap;
    }

    /** The name the {@code joint} setting uses. */
    public String key() {
        return key;
    }

    /** The kind with this name, or null. */
    public static JointKind ofKey(String key) {
        for (JointKind kind : values()) {
            if (kind.key.equals(key)) {
                return kind;
            }
        }
        return null;
    }

    /** Every name, for help texts and error messages: "original, servo, revolute-spring, muscle". */
    public static String keys() {
        StringBuilder names = new StringBuilder();
        for (JointKind kind : values()) {
            names.append(names.length() == 0 ? "" : ", ").append(kind.key);
        }
        return names.toString();
    }
}
