package net.geneticreanimation.sim;

import net.geneticreanimation.creature.PixelScale;
import java.util.Objects;
import net.geneticreanimation.creature.JointDrive;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.creature.Surface;

/**
 * Every physics constant of the worm world, with names, so that velocity and position
 * iterations cannot be swapped. Lengths, gravity and torque are in the original's units
 * (pixels, kg·px²/s²) and converted once through {@link PixelScale}; the time step is
 * fixed. Values outside the ranges checked here are refused because the solver is not
 * stable or not meaningful there. Immutable.
 *
 * @param metresPerPixel       the scale: metres per original pixel
 * @param timeStep             fixed physics step, seconds
 * @param velocityIterations   jbox2d velocity solver iterations per step
 * @param positionIterations   jbox2d position solver iterations per step
 * @param gravity              downward gravity, original px/s²
 * @param friction             friction coefficient of worm and ground
 * @param joint                how the segments are joined and driven
 * @param servoGain            with {@code joint=servo}: motor speed per radian of error, 1/s
 * @param servoMaxTorque       motor torque cap, kg·px²/s²
 * @param continuousCollision  jbox2d's continuous collision (time of impact); off by default
 * @param model                what else the simulation computes (the boxes' skin)
 * @param setae                the worm's bristles: friction sliding tail-wards over head-wards
 * @param jointStrength        the joints' spring constant or torque cap, times the original's
 * @param strengthScalesWithGravity whether the joints' strength is also multiplied by gravity / 10
 * @param muscleStrength       with {@code joint=muscle}: one muscle's force cap, kg·px/s², before the joint strength
 */
public record PhysicsSettings(double metresPerPixel, double timeStep, int velocityIterations,
                              int positionIterations, double gravity, double friction,
                              JointKind joint, double servoGain, double servoMaxTorque, boolean continuousCollision,
                              ModelVersion model, double setae, double jointStrength,
                              boolean strengthScalesWithGravity, double muscleStrength) {

    public static final double MIN_TIME_STEP = 1.0 / 1000;
    public static final double MAX_TIME_STEP = 1.0 / 15;
    /**
     * jbox2d is tuned for moving bodies of 0.1 to 10 m (its contact skin is 0.01 m and a body
     * moves at most 2 m per step): at this scale a 20 x 10 px segment is 0.2 x 0.1 m. Below it,
     * measured, extreme worms fly off beyond {@code Trial.SANE_BOUND_PX} (up to 12 of 12 at
     * 0.001 m/px with the longest time step); see docs/reliability.md.
     */
    public static final double MIN_METRES_PER_PIXEL = 0.01;
    /** At this scale a segment is 10 x 5 m, the top of jbox2d's range. */
    public static final double MAX_METRES_PER_PIXEL = 0.5;
    /**
     * About 13 times the original spring's strongest push (785). Measured over the corners of
     * the allowed ranges with 12 extreme genomes: no simulation broke at 10^4, while at 10^5,
     * at the corner with the smallest scale, longest step, strongest gravity and one solver
     * iteration, every worm did (they fling themselves beyond the sane bound).
     */
    public static final double MAX_SERVO_TORQUE = 1.0e4;
    public static final double MIN_SERVO_TORQUE = 0.01;
    public static final double MIN_SERVO_GAIN = 0.01;
    public static final double MAX_SERVO_GAIN = 1000;
    public static final int MAX_ITERATIONS = 200;
    public static final double MAX_GRAVITY = 1000;
    public static final double MAX_FRICTION = 10;
    /** The original's gravity, px/s²: the weight at which the joints have their original strength. */
    public static final double ORIGINAL_GRAVITY = 10;
    public static final double MIN_JOINT_STRENGTH = 0.01;
    /**
     * Ten times the original's spring (or the servo's default torque): the range measured stable
     * by the stability sweep (docs/reliability.md). Scaled with gravity, the product must stay in
     * it too.
     */
    public static final double MAX_JOINT_STRENGTH = 10;
    public static final double MIN_MUSCLE_STRENGTH = 0.01;
    /**
     * A hundred times a segment's weight in the original's gravity, more than the strongest
     * push the muscle's fixed spring gives over its whole range (25 kg/s² × 16 px = 400): above
     * it the cap changes nothing but the damping. The force times the joint strength must stay
     * in it too; the stability sweep covers it (docs/reliability.md).
     */
    public static final double MAX_MUSCLE_STRENGTH = 1000;

    public PhysicsSettings {
        requireIn("metres per pixel", metresPerPixel, MIN_METRES_PER_PIXEL, MAX_METRES_PER_PIXEL);
        requireIn("time step", timeStep, MIN_TIME_STEP, MAX_TIME_STEP);
        requireIn("velocity iterations", velocityIterations, 1, MAX_ITERATIONS);
        requireIn("position iterations", positionIterations, 1, MAX_ITERATIONS);
        requireIn("gravity", gravity, 0.0, MAX_GRAVITY);
        requireIn("friction", friction, 0.0, MAX_FRICTION);
        Objects.requireNonNull(joint, "joint");
        requireIn("servo gain", servoGain, MIN_SERVO_GAIN, MAX_SERVO_GAIN);
        requireIn("servo torque", servoMaxTorque, MIN_SERVO_TORQUE, MAX_SERVO_TORQUE);
        Objects.requireNonNull(model, "model");
        requireIn("setae", setae, Setae.MIN_RATIO, Setae.MAX_RATIO);
        requireIn("joint strength", jointStrength, MIN_JOINT_STRENGTH, MAX_JOINT_STRENGTH);
        // The fields are not assigned yet in a compact constructor: work from the parameters.
        double effective = effectiveJointStrength(jointStrength, strengthScalesWithGravity, gravity);
        requireIn("joint strength times gravity / 10", effective, MIN_JOINT_STRENGTH, MAX_JOINT_STRENGTH);
        if (joint == JointKind.SERVO) {
            requireIn("servo torque times the joint strength", servoMaxTorque * effective, 0, MAX_SERVO_TORQUE);
        }
        requireIn("muscle strength", muscleStrength, MIN_MUSCLE_STRENGTH, MAX_MUSCLE_STRENGTH);
        if (joint == JointKind.MUSCLE) {
            requireIn("muscle strength times the joint strength", muscleStrength * effective, 0, MAX_MUSCLE_STRENGTH);
        }
    }

    /** The factor on the joints' strength that these three settings give: see {@link #effectiveJointStrength()}. */
    public static double effectiveJointStrength(double strength, boolean scalesWithGravity, double gravity) {
        return scalesWithGravity ? strength * (gravity / ORIGINAL_GRAVITY) : strength;
    }

    /**
     * The factor on the joints' strength: {@code jointStrength}, and with
     * {@code strengthScalesWithGravity} times gravity over the original's 10 px/s², so that a
     * heavier world has proportionally stronger worms.
     */
    public double effectiveJointStrength() {
        return effectiveJointStrength(jointStrength, strengthScalesWithGravity, gravity);
    }

    /** The worm's bristles. */
    public Setae bristles() {
        return new Setae(setae);
    }

    private static void requireIn(String name, double value, double min, double max) {
        if (!(value >= min && value <= max)) {
            throw new IllegalArgumentException(name + " must be in [" + min + ", " + max + "], was " + value);
        }
    }

    /** These settings with other solver iteration counts. */
    public PhysicsSettings withIterations(int velocity, int position) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocity, position, gravity, friction, joint, servoGain,
                servoMaxTorque, continuousCollision, model, setae, jointStrength, strengthScalesWithGravity, muscleStrength);
    }

    /** These settings with another gravity, px/s². */
    public PhysicsSettings withGravity(double pxPerSecondSquared) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, pxPerSecondSquared,
                friction, joint, servoGain, servoMaxTorque, continuousCollision, model, setae, jointStrength, strengthScalesWithGravity, muscleStrength);
    }

    /** These settings with another joint. */
    public PhysicsSettings withJoint(JointKind kind) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, gravity, friction,
                kind, servoGain, servoMaxTorque, continuousCollision, model, setae, jointStrength, strengthScalesWithGravity, muscleStrength);
    }

    /** These settings with continuous collision on or off. */
    public PhysicsSettings withContinuousCollision(boolean on) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, gravity, friction,
                joint, servoGain, servoMaxTorque, on, model, setae, jointStrength, strengthScalesWithGravity, muscleStrength);
    }

    /** These settings with bristles of {@code ratio} on the worm. */
    public PhysicsSettings withSetae(double ratio) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, gravity, friction,
                joint, servoGain, servoMaxTorque, continuousCollision, model, ratio, jointStrength,
                strengthScalesWithGravity, muscleStrength);
    }

    /** These settings with another joint strength, scaled with gravity or not. */
    public PhysicsSettings withJointStrength(double strength, boolean scalesWithGravity) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, gravity, friction,
                joint, servoGain, servoMaxTorque, continuousCollision, model, setae, strength, scalesWithGravity, muscleStrength);
    }

    /** These settings with another muscle force cap, kg·px/s². */
    public PhysicsSettings withMuscleStrength(double force) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, gravity, friction,
                joint, servoGain, servoMaxTorque, continuousCollision, model, setae, jointStrength,
                strengthScalesWithGravity, force);
    }

    /** These settings under another model version. */
    public PhysicsSettings withModel(ModelVersion version) {
        return new PhysicsSettings(metresPerPixel, timeStep, velocityIterations, positionIterations, gravity, friction,
                joint, servoGain, servoMaxTorque, continuousCollision, version, setae, jointStrength,
                strengthScalesWithGravity, muscleStrength);
    }

    public PixelScale scale() {
        return new PixelScale(metresPerPixel);
    }

    /** The surface of every box, worm, ground and wall alike: the friction and the model's skin. */
    public Surface surface() {
        return model.surface(scale(), friction);
    }

    public JointDrive drive() {
        return JointDrive.of(joint, servoGain, servoMaxTorque, muscleStrength, effectiveJointStrength(), timeStep);
    }
}
