package net.geneticreanimation.sim;

import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Servo;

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
 * @param servoGain            motor speed per radian of error, 1/s
 * @param servoMaxTorque       motor torque cap, kg·px²/s²
 * @param continuousCollision  jbox2d's continuous collision (time of impact); off by default
 */
public record PhysicsSettings(double metresPerPixel, double timeStep, int velocityIterations,
                              int positionIterations, double gravity, double friction,
                              double servoGain, double servoMaxTorque, boolean continuousCollision) {

    public static final double MIN_TIME_STEP = 1.0 / 1000;
    public static final double MAX_TIME_STEP = 1.0 / 15;

    public PhysicsSettings {
        requireIn("metres per pixel", metresPerPixel, 0.001, 1.0);
        requireIn("time step", timeStep, MIN_TIME_STEP, MAX_TIME_STEP);
        requireIn("velocity iterations", velocityIterations, 1, 200);
        requireIn("position iterations", positionIterations, 1, 200);
        requireIn("gravity", gravity, 0.0, 1000.0);
        requireIn("friction", friction, 0.0, 10.0);
        requireIn("servo gain", servoGain, 0.01, 1000.0);
        requireIn("servo torque", servoMaxTorque, 0.01, 1.0e6);
    }

    private static void requireIn(String name, double value, double min, double max) {
        if (!(value >= min && value <= max)) {
            throw new IllegalArgumentException(name + " must be in [" + min + ", " + max + "], was " + value);
        }
    }

    public PixelScale scale() {
        return new PixelScale(metresPerPixel);
    }

    public Servo servo() {
        return new Servo(servoGain, servoMaxTorque, Servo.ORIGINAL_REST_ANGLE_STEP);
    }
}
