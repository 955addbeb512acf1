package net.geneticreanimation.sim;

import java.util.Objects;
import java.util.Optional;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.base.Refusal;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.DriveParameter;
import net.geneticreanimation.creature.DriveSettings;
import net.geneticreanimation.creature.JointDrive;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.creature.Surface;

/**
 * Every physics constant of an animal's world, with names, so that velocity and position
 * iterations cannot be swapped; each setting declared once, here or by the component it
 * configures ({@link Surface#FRICTION}, {@link Setae#SETAE}, {@link Habitat#DRAG}, ...), which
 * also checks its range, and the rules between them kept in {@link #problem}. Lengths, gravity and torque are in the original's units
 * (pixels, kg·px²/s²) and converted once through {@link PixelScale}; the time step is
 * fixed. Values outside the ranges checked here are refused because the solver is not
 * stable or not meaningful there. Build one with {@link #builder} or copy one with
 * {@link #toBuilder} (or a {@code with...} method): no code lists the components in order.
 * Immutable.
 *
 * @param metresPerPixel       the scale: metres per original pixel
 * @param timeStep             fixed physics step, seconds
 * @param velocityIterations   jbox2d velocity solver iterations per step
 * @param positionIterations   jbox2d position solver iterations per step
 * @param gravity              downward gravity, original px/s²
 * @param friction             friction coefficient of the parts and the ground
 * @param restitution          bounciness of the parts and the ground, in [0, 1]: 0 no bounce (the original's)
 * @param joint                how the parts are joined and driven
 * @param drives               every joint drive's own parameters (the servo's gain, the muscles' force cap, ...)
 * @param continuousCollision  jbox2d's continuous collision (time of impact); off by default
 * @param model                what else the simulation computes (the boxes' skin)
 * @param setae                the bristles on every part: friction sliding tail-wards over head-wards
 * @param jointStrength        the joints' spring constant or torque cap, times the original's
 * @param strengthScalesWithGravity whether the joints' strength is also multiplied by gravity / 10
 * @param habitat              the ground's shape and what the animal moves through (flat, in air: the original's)
 * @param task                 what turns a life into its fitness (distance: the original's)
 * @param followPeriod         steps between moves of the follow task's target
 * @param followSeed           the seed of the follow task's targets' sides and distances
 * @param followVaries         whether each generation gets its own follow targets, from a seed drawn from followSeed
 */
public record PhysicsSettings(double metresPerPixel, double timeStep, int velocityIterations,
                              int positionIterations, double gravity, double friction,
                              JointKind joint, DriveSettings drives, boolean continuousCollision,
                              ModelVersion model, double setae, double jointStrength,
                              boolean strengthScalesWithGravity, double restitution, Habitat habitat,
                              Task task, int followPeriod, long followSeed, Habitat.Varies followVaries) {

    public static final double MIN_TIME_STEP = 1.0 / 1000;
    public static final double MAX_TIME_STEP = 1.0 / 15;
    /**
     * jbox2d is tuned for moving bodies of 0.1 to 10 m (its contact skin is 0.01 m and a body
     * moves at most 2 m per step): at this scale a worm's 20 x 10 px segment is 0.2 x 0.1 m. Below it
     * extreme worms fly off beyond {@code Trial.SANE_BOUND_PX} (measured in
     * docs/history/reliability.md).
     */
    public static final double MIN_METRES_PER_PIXEL = 0.01;
    /** At this scale a worm's segment is 10 x 5 m, the top of jbox2d's range. */
    public static final double MAX_METRES_PER_PIXEL = 0.5;
    public static final int MAX_ITERATIONS = 200;
    public static final double MAX_GRAVITY = 1000;
    /** The original's gravity, px/s²: the weight at which the joints have their original strength. */
    public static final double ORIGINAL_GRAVITY = 10;
    public static final double MIN_JOINT_STRENGTH = 0.01;
    /**
     * Ten times the original's spring (or the servo's default torque): the range measured stable
     * by the stability sweep (docs/reliability.md). Scaled with gravity, the product must stay in
     * it too.
     */
    public static final double MAX_JOINT_STRENGTH = 10;

    public static final Parameter METRES_PER_PIXEL = Parameter.decimal("metres-per-pixel", MIN_METRES_PER_PIXEL,
            MAX_METRES_PER_PIXEL, "0.02", "M", "Metres per original pixel: a 20 x 10 px part (a worm's segment) is a 0.4 x 0.2 m box.");
    public static final Parameter TIME_STEP = Parameter.decimal("time-step", MIN_TIME_STEP, MAX_TIME_STEP,
            "0.016666666666666666", "SECONDS", "Fixed physics step, seconds (the original's 1/60 s).");
    public static final Parameter VELOCITY_ITERATIONS = Parameter.whole("velocity-iterations", 1, MAX_ITERATIONS, "20",
            "N", "jbox2d velocity solver iterations per step. The original's engine ran 20 iterations.");
    public static final Parameter POSITION_ITERATIONS = Parameter.whole("position-iterations", 1, MAX_ITERATIONS,
            "10", "N", "jbox2d position solver iterations per step.");
    public static final Parameter GRAVITY = Parameter.decimal("gravity", 0, MAX_GRAVITY, "10", "PX_PER_S2",
            "Downward gravity in px/s^2 (the original's 10: a slow, floaty world).");
    public static final Parameter JOINT_STRENGTH = Parameter.decimal("joint-strength", MIN_JOINT_STRENGTH,
            MAX_JOINT_STRENGTH, "1", "FACTOR", "Multiplies the joints' strength: the original spring's constant "
            + "(joint=original, revolute-spring), the servo's torque cap (joint=servo) or the muscles' force cap "
            + "(joint=muscle). 1 is the original's.");
    public static final Parameter STRENGTH_SCALES_WITH_GRAVITY = Parameter.typed("strength-scales-with-gravity",
            "false", "BOOLEAN", "Also multiply the joints' strength by gravity / 10, so that a heavier world has "
            + "proportionally stronger animals (the product with joint-strength at most 10).");
    public static final Parameter CONTINUOUS_COLLISION = Parameter.typed("continuous-collision", "false", "BOOLEAN",
            "jbox2d continuous collision (time of impact). Off: the worm is too slow to tunnel, see docs.");

    public PhysicsSettings {
        METRES_PER_PIXEL.check(metresPerPixel);
        TIME_STEP.check(timeStep);
        VELOCITY_ITERATIONS.check(velocityIterations);
        POSITION_ITERATIONS.check(positionIterations);
        GRAVITY.check(gravity);
        Surface.FRICTION.check(friction);
        Objects.requireNonNull(joint, "joint");
        Objects.requireNonNull(drives, "drives");
        Objects.requireNonNull(model, "model");
        Setae.SETAE.check(setae);
        JOINT_STRENGTH.check(jointStrength);
        Surface.RESTITUTION.check(restitution);
        Objects.requireNonNull(habitat, "habitat");
        Objects.requireNonNull(task, "task");
        TaskParameters.FOLLOW_PERIOD.check(followPeriod);
        Objects.requireNonNull(followVaries, "followVaries");
        // The fields are not assigned yet in a compact constructor: work from the parameters.
        Refusal.check(problem(jointStrength, strengthScalesWithGravity, gravity, joint, drives));
    }

    /**
     * The rules between these settings, kept here once: each setting is in range, but the joint
     * strength scaled with gravity must be too, and so must a drive's torque or force cap times the
     * strength. The first broken, or none.
     */
    public static Optional<Refusal> problem(double jointStrength, boolean strengthScalesWithGravity, double gravity,
                                            JointKind joint, DriveSettings drives) {
        double strength = effectiveJointStrength(jointStrength, strengthScalesWithGravity, gravity);
        if (strengthScalesWithGravity && !(strength >= MIN_JOINT_STRENGTH && strength <= MAX_JOINT_STRENGTH)) {
            return Optional.of(Refusal.of(JOINT_STRENGTH.key() + " x gravity / 10 must be in [" + MIN_JOINT_STRENGTH
                    + ", " + MAX_JOINT_STRENGTH + "] with " + STRENGTH_SCALES_WITH_GRAVITY.key() + "=true, was "
                    + strength, JOINT_STRENGTH, GRAVITY, STRENGTH_SCALES_WITH_GRAVITY));
        }
        for (DriveParameter parameter : joint.parameters()) {
            double scaled = drives.get(parameter) * strength;
            if (parameter.timesStrength() && scaled > parameter.max()) {
                return Optional.of(Refusal.of(parameter.key() + " x the joint strength must be at most "
                        + parameter.max() + ", was " + scaled, JOINT_STRENGTH, parameter, GRAVITY,
                        STRENGTH_SCALES_WITH_GRAVITY, Blueprint.JOINT));
            }
        }
        return Optional.empty();
    }

    /**
     * The strongest effective joint strength the original's joint may have on a joint whose
     * lighter part weighs {@code lightestMass} worm segments: the worm's {@link #MAX_JOINT_STRENGTH}
     * times the mass squared (at most 1). Its spring impulse is sized for a segment; a part of
     * mass m gets a speed of 1/m times a segment's from it and an energy of 1/m, and the
     * stability sweep broke light legs at the linear allowance (docs/reliability.md).
     */
    public static double maxOriginalJointStrength(double lightestMass) {
        double share = Math.min(1, lightestMass);
        return MAX_JOINT_STRENGTH * share * share;
    }

    /** The factor on the joints' strength that these three settings give: see {@link #effectiveJointStrength()}. */
    public static double effectiveJointStrength(double strength, boolean scalesWithGravity, double gravity) {
        return scalesWithGravity ? strength * (gravity / ORIGINAL_GRAVITY) : strength;
    }

    /**
     * The factor on the joints' strength: {@code jointStrength}, and with
     * {@code strengthScalesWithGravity} times gravity over the original's 10 px/s², so that a
     * heavier world has proportionally stronger animals.
     */
    public double effectiveJointStrength() {
        return effectiveJointStrength(jointStrength, strengthScalesWithGravity, gravity);
    }

    /** The bristles on every part. */
    public Setae bristles() {
        return new Setae(setae);
    }

    /** A builder that starts from the built-in defaults (the original's world): set only what differs. */
    public static Builder builder() {
        return new Builder();
    }

    /** A builder that starts from these settings. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** These settings with other solver iteration counts. */
    public PhysicsSettings withIterations(int velocity, int position) {
        return toBuilder().velocityIterations(velocity).positionIterations(position).build();
    }

    /** These settings with another gravity, px/s². */
    public PhysicsSettings withGravity(double pxPerSecondSquared) {
        return toBuilder().gravity(pxPerSecondSquared).build();
    }

    /** These settings with another joint. */
    public PhysicsSettings withJoint(JointKind kind) {
        return toBuilder().joint(kind).build();
    }

    /** These settings with continuous collision on or off. */
    public PhysicsSettings withContinuousCollision(boolean on) {
        return toBuilder().continuousCollision(on).build();
    }

    /** These settings with bristles of {@code ratio} on every part. */
    public PhysicsSettings withSetae(double ratio) {
        return toBuilder().setae(ratio).build();
    }

    /** These settings with another joint strength, scaled with gravity or not. */
    public PhysicsSettings withJointStrength(double strength, boolean scalesWithGravity) {
        return toBuilder().jointStrength(strength).strengthScalesWithGravity(scalesWithGravity).build();
    }

    /** These settings with a joint drive's parameter at {@code value}. */
    public PhysicsSettings with(DriveParameter parameter, double value) {
        return toBuilder().drive(parameter, value).build();
    }

    /** These settings with another task. */
    public PhysicsSettings withTask(Task value) {
        return toBuilder().task(value).build();
    }

    /** These settings under another model version. */
    public PhysicsSettings withModel(ModelVersion version) {
        return toBuilder().model(version).build();
    }

    /** These settings in the world of generation {@code generation} of a run of {@code runSeed}: see {@link Habitat#inGeneration}. */
    public PhysicsSettings inGeneration(long runSeed, int generation) {
        Habitat own = habitat.inGeneration(runSeed, generation);
        if (followVaries != Habitat.Varies.NEVER) {
            // The follow targets too, with a seed of their own for that generation, no longer varying.
            return toBuilder().habitat(own).followSeed(Task.followSeedInGeneration(followSeed, generation))
                    .followVaries(Habitat.Varies.NEVER).build();
        }
        return own == habitat ? this : toBuilder().habitat(own).build();
    }

    /** Whether each generation has a world of its own: its drawing of the terrain, or its follow targets. */
    public boolean variesByGeneration() {
        return habitat.varies() != Habitat.Varies.NEVER || followVaries != Habitat.Varies.NEVER;
    }

    public PixelScale scale() {
        return new PixelScale(metresPerPixel);
    }

    /** The surface of every box, the animal's parts, ground and wall alike: the friction, the restitution and the model's skin. */
    public Surface surface() {
        return new Surface((float) friction, (float) restitution, model.skinMetres(scale()));
    }

    public JointDrive drive() {
        return drive(joint);
    }

    /** The drive of a joint of {@code kind} (a body's joint may name its own): its parameters from these settings. */
    public JointDrive drive(JointKind kind) {
        return kind.drive(drives, effectiveJointStrength(), timeStep);
    }

    /**
     * Physics settings by name, one component at a time, the others as they started;
     * {@link #build} checks them all.
     * Not thread-safe: a builder belongs to the code that fills it.
     */
    public static final class Builder {
        private double metresPerPixel = METRES_PER_PIXEL.defaultDecimal();
        private double timeStep = TIME_STEP.defaultDecimal();
        private int velocityIterations = VELOCITY_ITERATIONS.defaultWhole();
        private int positionIterations = POSITION_ITERATIONS.defaultWhole();
        private double gravity = GRAVITY.defaultDecimal();
        private double friction = Surface.FRICTION.defaultDecimal();
        private JointKind joint = Keyed.byKey(JointKind.class, Blueprint.JOINT.defaultText()).orElseThrow();
        private DriveSettings drives = DriveSettings.defaults();
        private boolean continuousCollision = Boolean.parseBoolean(CONTINUOUS_COLLISION.defaultText());
        private ModelVersion model = Keyed.byKey(ModelVersion.class, ModelVersion.MODEL.defaultText()).orElseThrow();
        private double setae = Setae.SETAE.defaultDecimal();
        private double jointStrength = JOINT_STRENGTH.defaultDecimal();
        private boolean strengthScalesWithGravity = Boolean.parseBoolean(STRENGTH_SCALES_WITH_GRAVITY.defaultText());
        private double restitution = Surface.RESTITUTION.defaultDecimal();
        private Habitat habitat = Habitat.ORIGINAL;
        private Task task = Keyed.byKey(Task.ALL, TaskParameters.TASK.defaultText()).orElseThrow();
        private int followPeriod = TaskParameters.FOLLOW_PERIOD.defaultWhole();
        private long followSeed = Long.parseLong(TaskParameters.FOLLOW_SEED.defaultText());
        private Habitat.Varies followVaries = Habitat.Varies.NEVER;

        private Builder() {
        }

        private Builder(PhysicsSettings from) {
            metresPerPixel = from.metresPerPixel;
            timeStep = from.timeStep;
            velocityIterations = from.velocityIterations;
            positionIterations = from.positionIterations;
            gravity = from.gravity;
            friction = from.friction;
            joint = from.joint;
            drives = from.drives;
            continuousCollision = from.continuousCollision;
            model = from.model;
            setae = from.setae;
            jointStrength = from.jointStrength;
            strengthScalesWithGravity = from.strengthScalesWithGravity;
            restitution = from.restitution;
            habitat = from.habitat;
            task = from.task;
            followPeriod = from.followPeriod;
            followSeed = from.followSeed;
            followVaries = from.followVaries;
        }

        public Builder metresPerPixel(double value) {
            metresPerPixel = value;
            return this;
        }

        public Builder timeStep(double seconds) {
            timeStep = seconds;
            return this;
        }

        public Builder velocityIterations(int value) {
            velocityIterations = value;
            return this;
        }

        public Builder positionIterations(int value) {
            positionIterations = value;
            return this;
        }

        /** Both solver iteration counts at once. */
        public Builder iterations(int value) {
            return velocityIterations(value).positionIterations(value);
        }

        public Builder gravity(double pxPerSecondSquared) {
            gravity = pxPerSecondSquared;
            return this;
        }

        public Builder friction(double value) {
            friction = value;
            return this;
        }

        public Builder joint(JointKind kind) {
            joint = kind;
            return this;
        }

        /** A joint drive's parameter; it must be in its range. */
        public Builder drive(DriveParameter parameter, double value) {
            drives = drives.with(parameter, value);
            return this;
        }

        public Builder continuousCollision(boolean on) {
            continuousCollision = on;
            return this;
        }

        public Builder model(ModelVersion version) {
            model = version;
            return this;
        }

        public Builder setae(double ratio) {
            setae = ratio;
            return this;
        }

        public Builder jointStrength(double factor) {
            jointStrength = factor;
            return this;
        }

        public Builder strengthScalesWithGravity(boolean scales) {
            strengthScalesWithGravity = scales;
            return this;
        }

        public Builder restitution(double value) {
            restitution = value;
            return this;
        }

        public Builder habitat(Habitat value) {
            habitat = value;
            return this;
        }

        public Builder terrain(net.geneticreanimation.creature.Terrain terrain) {
            habitat = new Habitat(terrain, habitat.varies(), habitat.medium(), habitat.drag());
            return this;
        }

        public Builder terrainVaries(Habitat.Varies varies) {
            habitat = new Habitat(habitat.terrain(), varies, habitat.medium(), habitat.drag());
            return this;
        }

        public Builder medium(net.geneticreanimation.creature.Medium medium) {
            habitat = new Habitat(habitat.terrain(), habitat.varies(), medium, habitat.drag());
            return this;
        }

        public Builder drag(double value) {
            habitat = new Habitat(habitat.terrain(), habitat.varies(), habitat.medium(), value);
            return this;
        }

        public Builder task(Task value) {
            task = value;
            return this;
        }

        public Builder followPeriod(int steps) {
            followPeriod = steps;
            return this;
        }

        public Builder followSeed(long seed) {
            followSeed = seed;
            return this;
        }

        public Builder followVaries(Habitat.Varies varies) {
            followVaries = varies;
            return this;
        }

        /** Why these values do not go together, if they do not: the record's own rules ({@link PhysicsSettings#problem}). */
        public Optional<Refusal> problem() {
            return PhysicsSettings.problem(jointStrength, strengthScalesWithGravity, gravity, joint, drives);
        }

        /** The settings, checked: an {@link IllegalArgumentException} names the first out of range. */
        public PhysicsSettings build() {
            return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, gravity,
                    friction, joint, drives, continuousCollision, model, setae, jointStrength,
                    strengthScalesWithGravity, restitution, habitat, task, followPeriod, followSeed, followVaries);
        }
    }
}
