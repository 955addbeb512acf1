package net.geneticreanimation.io;

import java.util.EnumMap;
import java.util.Map;
import java.util.Objects;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.sim.PhysicsSettings;

/**
 * Everything that determines a run's results: with the same config (and starting population)
 * a run is reproduced bit for bit, whatever the thread count. Immutable; validated.
 *
 * @param generations how many generations, counting generation 0; at least 1
 * @param seed        the run's single random seed
 * @param lifespan    physics steps per creature; at least 1
 */
public record RunConfig(int generations, long seed, int lifespan, GaSettings ga, PhysicsSettings physics) {
    public static final int MAX_GENERATIONS = 10_000_000;
    public static final int MAX_LIFESPAN = 10_000_000;

    public RunConfig {
        Objects.requireNonNull(ga, "ga");
        Objects.requireNonNull(physics, "physics");
        if (generations < 1 || generations > MAX_GENERATIONS) {
            throw new IllegalArgumentException("generations must be in 1.." + MAX_GENERATIONS + ", was " + generations);
        }
        if (lifespan < 1 || lifespan > MAX_LIFESPAN) {
            throw new IllegalArgumentException("life span must be in 1.." + MAX_LIFESPAN + " steps, was " + lifespan);
        }
    }

    /** The built-in defaults, from {@code config/default.properties}. */
    public static RunConfig defaults() {
        try {
            return from(SettingsFile.defaults());
        } catch (InvalidSettingException e) {
            throw new IllegalStateException("built-in defaults are invalid: " + e.getMessage(), e);
        }
    }

    /** Checks and converts raw values, which must hold every setting. */
    public static RunConfig from(SettingValues values) throws InvalidSettingException {
        Reader r = new Reader(values);
        int populationSize = r.integer(Setting.POPULATION, 2, PopulationFile.MAX_POPULATION);
        GaSettings ga = new GaSettings(
                populationSize,
                r.decimal(Setting.CROSSOVER_RATE, 0, 1),
                r.decimal(Setting.MUTATION_RATE, 0, 1),
                r.integer(Setting.TOURNAMENT_SIZE, 1, 1000),
                r.integer(Setting.ELITE, 0, populationSize));
        PhysicsSettings physics = new PhysicsSettings(
                r.decimal(Setting.METRES_PER_PIXEL, PhysicsSettings.MIN_METRES_PER_PIXEL,
                        PhysicsSettings.MAX_METRES_PER_PIXEL),
                r.decimal(Setting.TIME_STEP, PhysicsSettings.MIN_TIME_STEP, PhysicsSettings.MAX_TIME_STEP),
                r.integer(Setting.VELOCITY_ITERATIONS, 1, 200),
                r.integer(Setting.POSITION_ITERATIONS, 1, 200),
                r.decimal(Setting.GRAVITY, 0, 1000),
                r.decimal(Setting.FRICTION, 0, 10),
                r.joint(Setting.JOINT),
                r.decimal(Setting.SERVO_GAIN, 0.01, 1000),
                r.decimal(Setting.SERVO_MAX_TORQUE, 0.01, PhysicsSettings.MAX_SERVO_TORQUE),
                r.bool(Setting.CONTINUOUS_COLLISION));
        return new RunConfig(
                r.integer(Setting.GENERATIONS, 1, MAX_GENERATIONS),
                r.seed(Setting.SEED),
                r.integer(Setting.LIFESPAN, 1, MAX_LIFESPAN),
                ga, physics);
    }

    /** Every setting as the text a settings file holds; doubles as Java prints them, so they read back exactly. */
    public Map<Setting, String> toValues() {
        Map<Setting, String> v = new EnumMap<>(Setting.class);
        v.put(Setting.GENERATIONS, Integer.toString(generations));
        v.put(Setting.POPULATION, Integer.toString(ga.populationSize()));
        v.put(Setting.CROSSOVER_RATE, Double.toString(ga.crossoverRate()));
        v.put(Setting.MUTATION_RATE, Double.toString(ga.mutationRate()));
        v.put(Setting.TOURNAMENT_SIZE, Integer.toString(ga.tournamentSize()));
        v.put(Setting.ELITE, Integer.toString(ga.eliteCount()));
        v.put(Setting.SEED, Long.toString(seed));
        v.put(Setting.LIFESPAN, Integer.toString(lifespan));
        v.put(Setting.METRES_PER_PIXEL, Double.toString(physics.metresPerPixel()));
        v.put(Setting.TIME_STEP, Double.toString(physics.timeStep()));
        v.put(Setting.VELOCITY_ITERATIONS, Integer.toString(physics.velocityIterations()));
        v.put(Setting.POSITION_ITERATIONS, Integer.toString(physics.positionIterations()));
        v.put(Setting.GRAVITY, Double.toString(physics.gravity()));
        v.put(Setting.FRICTION, Double.toString(physics.friction()));
        v.put(Setting.JOINT, physics.joint().key());
        v.put(Setting.SERVO_GAIN, Double.toString(physics.servoGain()));
        v.put(Setting.SERVO_MAX_TORQUE, Double.toString(physics.servoMaxTorque()));
        v.put(Setting.CONTINUOUS_COLLISION, Boolean.toString(physics.continuousCollision()));
        return v;
    }

    /** This config as raw values from {@code origin}, e.g. to layer command-line options over it. */
    public SettingValues toSettingValues(String origin) {
        SettingValues values = SettingValues.empty();
        for (Map.Entry<Setting, String> e : toValues().entrySet()) {
            values = values.with(e.getKey(), e.getValue(), origin);
        }
        return values;
    }

    private record Reader(SettingValues values) {
        int integer(Setting setting, long min, long max) throws InvalidSettingException {
            SettingValues.Value value = values.get(setting);
            Long number = Numbers.integer(value.text());
            if (number == null) {
                throw invalid(value, setting.key() + " must be a whole number, was '" + Numbers.excerpt(value.text()) + "'");
            }
            if (number < min || number > max) {
                throw invalid(value, setting.key() + " must be in " + min + ".." + max + ", was " + number);
            }
            return (int) (long) number;
        }

        long seed(Setting setting) throws InvalidSettingException {
            SettingValues.Value value = values.get(setting);
            try {
                return Long.parseLong(value.text());
            } catch (NumberFormatException e) {
                throw invalid(value, setting.key() + " must be a whole number that fits in 64 bits, was '"
                        + Numbers.excerpt(value.text()) + "'");
            }
        }

        double decimal(Setting setting, double min, double max) throws InvalidSettingException {
            SettingValues.Value value = values.get(setting);
            Double number = Numbers.decimal(value.text());
            if (number == null) {
                throw invalid(value, setting.key() + " must be a finite decimal number, was '"
                        + Numbers.excerpt(value.text()) + "'");
            }
            if (number < min || number > max) {
                throw invalid(value, setting.key() + " must be in [" + min + ", " + max + "], was " + number);
            }
            return number;
        }

        JointKind joint(Setting setting) throws InvalidSettingException {
            SettingValues.Value value = values.get(setting);
            JointKind kind = JointKind.ofKey(value.text());
            if (kind == null) {
                throw invalid(value, setting.key() + " must be one of " + JointKind.keys() + ", was '"
                        + Numbers.excerpt(value.text()) + "'");
            }
            return kind;
        }

        boolean bool(Setting setting) throws InvalidSettingException {
            SettingValues.Value value = values.get(setting);
            return switch (value.text()) {
                case "true" -> true;
                case "false" -> false;
                default -> throw invalid(value, setting.key() + " must be true or false, was '"
                        + Numbers.excerpt(value.text()) + "'");
            };
        }

        private static InvalidSettingException invalid(SettingValues.Value value, String problem) {
            return new InvalidSettingException(value.origin(), problem);
        }
    }
}
