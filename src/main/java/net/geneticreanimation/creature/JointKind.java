package net.geneticreanimation.creature;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import net.geneticreanimation.base.Keyed;

/**
 * The ways a gap between two parts can be joined and driven, by the name the {@code joint}
 * setting gives them: each with what it is (for help texts), the parameters its drive declares
 * and the factory that builds its {@link JointDrive}. Adding a joint is its drive class plus an
 * entry here (whose joints may have angle limits, {@code Limits.ANGLE}, if the joint is
 * revolute); the settings, help texts and the window follow.
 */
public enum JointKind implements Keyed {
    /** The 2009 program's mechanism: a 10 px rod plus a spring impulse that turns the rod ({@link RodSpring}). */
    ORIGINAL("original", "the 2009 program's joint, a 10 px rod plus a spring impulse that turns the rod",
            List.of(), (parameters, strength, timeStep) ->
                    new RodSpring(JointDrive.ORIGINAL_SPRING_CONSTANT * strength, timeStep)),
    /** A revolute joint whose motor is a stiff servo on the angle between the parts ({@link Servo}). */
    SERVO("servo", "a revolute joint whose motor is a stiff servo on the angle between the parts",
            Servo.PARAMETERS, Servo::of, Limits.ANGLE),
    /** A revolute joint whose motor pushes with the original spring's torque ({@link RevoluteSpring}). */
    REVOLUTE_SPRING("revolute-spring", "a revolute joint whose motor pushes with the original spring's torque",
            List.of(), (parameters, strength, timeStep) ->
                    new RevoluteSpring(JointDrive.ORIGINAL_SPRING_CONSTANT * strength), Limits.ANGLE),
    /**
     * Two muscles per gap, along the top and the bottom edge, each a bounded spring-damper
     * towards a rest length its own brain output sets ({@link Muscle}): two outputs per gap.
     */
    MUSCLE("muscle", "two muscles per gap, along the top and the bottom edge, each a bounded spring towards a rest "
            + "length its own brain output sets, so that the body bends and changes its length",
            Muscle.PARAMETERS, Muscle::of, 2, true);

    private final String key;
    private final String description;
    private final List<DriveParameter> parameters;
    private final JointDrive.Factory factory;
    private final int outputsPerGap;
    private final boolean changesLength;
    private final Limits limits;

    /** Whether a kind's joints may have limits, and of what. */
    private enum Limits {
        /** None: the joint keeps no angle a body file could bound. */
        NONE,
        /** Angle limits, as a revolute joint has them. */
        ANGLE
    }

    JointKind(String key, String description, List<DriveParameter> parameters, JointDrive.Factory factory) {
        this(key, description, parameters, factory, 1, false, Limits.NONE);
    }

    JointKind(String key, String description, List<DriveParameter> parameters, JointDrive.Factory factory,
              Limits limits) {
        this(key, description, parameters, factory, 1, false, limits);
    }

    JointKind(String key, String description, List<DriveParameter> parameters, JointDrive.Factory factory,
              int outputsPerGap, boolean changesLength) {
        this(key, description, parameters, factory, outputsPerGap, changesLength, Limits.NONE);
    }

    JointKind(String key, String description, List<DriveParameter> parameters, JointDrive.Factory factory,
              int outputsPerGap, boolean changesLength, Limits limits) {
        this.key = key;
        this.description = description;
        this.parameters = List.copyOf(parameters);
        this.factory = factory;
        this.outputsPerGap = outputsPerGap;
        this.changesLength = changesLength;
        this.limits = limits;
    }

    /**
     * Whether the brain can change a gap's length, not only its bend: the muscles can; the rod
     * keeps its 10 px, and a revolute joint's gap shortens only as it bends.
     */
    public boolean changesLength() {
        return changesLength;
    }

    /** Whether a body file may give this kind's joints angle limits, as its entry says: the revolute joints can. */
    public boolean hasLimits() {
        return limits == Limits.ANGLE;
    }

    /** The kinds whose joints can have angle limits. */
    public static List<JointKind> withLimits() {
        return Arrays.stream(values()).filter(JointKind::hasLimits).toList();
    }

    /** How many brain outputs drive one gap: 1 (a rest angle), or 2 for the muscles (two rest lengths). */
    public int outputsPerGap() {
        return outputsPerGap;
    }

    /** The name the {@code joint} setting uses. */
    @Override
    public String key() {
        return key;
    }

    /** What it is, in a phrase, for help texts. */
    public String description() {
        return description;
    }

    /** The settings its drive takes, as the drive declares them. */
    public List<DriveParameter> parameters() {
        return parameters;
    }

    /**
     * Its drive, with its parameters from {@code settings} and its strength (the spring
     * constant, the torque cap or the force cap) times {@code strength}.
     */
    public JointDrive drive(DriveSettings settings, double strength, double timeStep) {
        return factory.create(settings, strength, timeStep);
    }

    /** Every kind's parameters, kind after kind. */
    public static List<DriveParameter> allParameters() {
        List<DriveParameter> all = new ArrayList<>();
        for (JointKind kind : values()) {
            all.addAll(kind.parameters);
        }
        return List.copyOf(all);
    }

    /** Every kind as "key (what it is)", the last after "or": for help texts. */
    public static String described() {
        return Keyed.described(List.of(values()), JointKind::description, " or ");
    }

    /** The kinds' keys, for a command-line option's candidates (picocli's {@code completionCandidates}). */
    public static final class Keys implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            return Arrays.stream(values()).map(JointKind::key).iterator();
        }
    }
}
