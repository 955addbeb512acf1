package net.geneticreanimation.io;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyPlan;
import net.geneticreanimation.creature.SensorKind;
import net.geneticreanimation.creature.Sensors;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.sim.ModelVersion;
import net.geneticreanimation.sim.PhysicsSettings;

/**
 * Everything that determines a run's results: with the same config (and starting population)
 * a run is reproduced bit for bit, whatever the thread count. Immutable; validated.
 *
 * @param generations how many generations, counting generation 0; at least 1
 * @param seed        the run's single random seed
 * @param lifespan    physics steps per creature; at least 1
 * @param blueprint   the creatures' body, sensors and brain layout, which fix the genome length
 */
public record RunConfig(int generations, long seed, int lifespan, GaSettings ga, PhysicsSettings physics,
                        Blueprint blueprint) {
    public static final int MAX_GENERATIONS = 10_000_000;
    public static final int MAX_LIFESPAN = 10_000_000;

    public RunConfig {
        Objects.requireNonNull(ga, "ga");
        Objects.requireNonNull(physics, "physics");
        Objects.requireNonNull(blueprint, "blueprint");
        if (generations < 1 || generations > MAX_GENERATIONS) {
            throw new IllegalArgumentException("generations must be in 1.." + MAX_GENERATIONS + ", was " + generations);
        }
        if (lifespan < 1 || lifespan > MAX_LIFESPAN) {
            throw new IllegalArgumentException("life span must be in 1.." + MAX_LIFESPAN + " steps, was " + lifespan);
        }
    }

    /** The built-in defaults, as {@link Setting} declares them. */
    public static RunConfig defaults() {
        try {
            return from(SettingsFile.defaults());
        } catch (InvalidSettingException e) {
            throw new IllegalStateException("built-in defaults are invalid: " + e.getMessage(), e);
        }
    }

    /**
     * The one layering of settings, lowest first: {@code base} (the built-in defaults, or a
     * run's own settings), then each settings file in order (such as {@code --config}), then
     * {@code options} (the command line).
     */
    public static RunConfig layered(SettingValues base, List<Path> files, SettingValues options)
            throws InputFileException, InvalidSettingException {
        SettingValues values = base;
        for (Path file : files) {
            values = values.overriddenBy(SettingsFile.read(file));
        }
        return from(values.overriddenBy(options));
    }

    /** Checks and converts raw values, which must hold every setting, the model version among them. */
    public static RunConfig from(SettingValues values) throws InvalidSettingException {
        checkModel(values.get(Setting.MODEL));
        Map<Setting, Object> v = new EnumMap<>(Setting.class);
        for (Setting setting : Setting.values()) {
            v.put(setting, setting.parse(values.get(setting)));
        }
        int populationSize = (Integer) v.get(Setting.POPULATION);
        int elite = (Integer) v.get(Setting.ELITE);
        if (elite > populationSize) {
            throw new InvalidSettingException(values.get(Setting.ELITE).origin(),
                    Setting.ELITE.key() + " must be in 0.." + populationSize + ", was " + elite);
        }
        checkJointStrength(values, v);
        GaSettings ga = new GaSettings(populationSize, (Double) v.get(Setting.CROSSOVER_RATE),
                (Double) v.get(Setting.MUTATION_RATE), (Integer) v.get(Setting.TOURNAMENT_SIZE), elite);
        PhysicsSettings physics = new PhysicsSettings(
                (Double) v.get(Setting.METRES_PER_PIXEL),
                (Double) v.get(Setting.TIME_STEP),
                (Integer) v.get(Setting.VELOCITY_ITERATIONS),
                (Integer) v.get(Setting.POSITION_ITERATIONS),
                (Double) v.get(Setting.GRAVITY),
                (Double) v.get(Setting.FRICTION),
                (JointKind) v.get(Setting.JOINT),
                (Double) v.get(Setting.SERVO_GAIN),
                (Double) v.get(Setting.SERVO_MAX_TORQUE),
                (Boolean) v.get(Setting.CONTINUOUS_COLLISION),
                (ModelVersion) v.get(Setting.MODEL),
                (Double) v.get(Setting.SETAE),
                (Double) v.get(Setting.JOINT_STRENGTH),
                (Boolean) v.get(Setting.STRENGTH_SCALES_WITH_GRAVITY),
                (Double) v.get(Setting.MUSCLE_STRENGTH));
        @SuppressWarnings("unchecked")
        Sensors sensors = new Sensors((List<SensorKind>) v.get(Setting.INPUTS), (Integer) v.get(Setting.SINE_PERIOD));
        Blueprint blueprint = new Blueprint(new BodyPlan((Integer) v.get(Setting.SEGMENTS)), sensors,
                (Integer) v.get(Setting.FREE_NODES)).forJoint(physics.joint());
        return new RunConfig((Integer) v.get(Setting.GENERATIONS), (Long) v.get(Setting.SEED),
                (Integer) v.get(Setting.LIFESPAN), ga, physics, blueprint);
    }

    /** The number of weights of every genome of this run. */
    public int genomeLength() {
        return blueprint.genomeLength();
    }

    /**
     * The settings that fix the genome length and what they give, for messages about a file
     * that does not fit: "segments=5, inputs=height, free-nodes=1: 5 nodes" (led by "joint=muscle, " for the muscles, whose two outputs per gap change it too).
     */
    public String brainSettings() {
        String joint = blueprint.outputsPerGap() == 1 ? ""
                : Setting.JOINT.key() + "=" + Setting.JOINT.textIn(this) + ", ";
        return joint + Setting.SEGMENTS.key() + "=" + Setting.SEGMENTS.textIn(this) + ", "
                + Setting.INPUTS.key() + "=" + Setting.INPUTS.textIn(this) + ", "
                + Setting.FREE_NODES.key() + "=" + Setting.FREE_NODES.textIn(this) + ": "
                + blueprint.brain().nodes() + " nodes";
    }

    /** This config with another population size (and the elite cut to fit it). */
    public RunConfig withPopulation(int size) {
        int elite = Math.min(ga.eliteCount(), size);
        return new RunConfig(generations, seed, lifespan, new GaSettings(size, ga.crossoverRate(),
                ga.mutationRate(), ga.tournamentSize(), elite), physics, blueprint);
    }

    /**
     * Refuses a joint strength that gravity scales beyond the stable range, or a servo whose
     * torque cap (or muscle whose force cap) the strength takes beyond its own: each setting is in range, their product not.
     */
    private static void checkJointStrength(SettingValues values, Map<Setting, Object> v) throws InvalidSettingException {
        boolean scales = (Boolean) v.get(Setting.STRENGTH_SCALES_WITH_GRAVITY);
        double strength = PhysicsSettings.effectiveJointStrength((Double) v.get(Setting.JOINT_STRENGTH), scales,
                (Double) v.get(Setting.GRAVITY));
        if (scales) {
            if (!(strength >= PhysicsSettings.MIN_JOINT_STRENGTH && strength <= PhysicsSettings.MAX_JOINT_STRENGTH)) {
                throw new InvalidSettingException(values.get(Setting.JOINT_STRENGTH).origin(), Setting.JOINT_STRENGTH.key()
                        + " x gravity / 10 must be in [" + PhysicsSettings.MIN_JOINT_STRENGTH + ", "
                        + PhysicsSettings.MAX_JOINT_STRENGTH + "] with " + Setting.STRENGTH_SCALES_WITH_GRAVITY.key()
                        + "=true, was " + strength);
            }
        }
        double torque = (Double) v.get(Setting.SERVO_MAX_TORQUE) * strength;
        if (v.get(Setting.JOINT) == JointKind.SERVO && torque > PhysicsSettings.MAX_SERVO_TORQUE) {
            throw new InvalidSettingException(values.get(Setting.JOINT_STRENGTH).origin(), Setting.SERVO_MAX_TORQUE.key()
                    + " x the joint strength must be at most " + PhysicsSettings.MAX_SERVO_TORQUE + ", was " + torque);
        }
        double force = (Double) v.get(Setting.MUSCLE_STRENGTH) * strength;
        if (v.get(Setting.JOINT) == JointKind.MUSCLE && force > PhysicsSettings.MAX_MUSCLE_STRENGTH) {
            throw new InvalidSettingException(values.get(Setting.JOINT_STRENGTH).origin(), Setting.MUSCLE_STRENGTH.key()
                    + " x the joint strength must be at most " + PhysicsSettings.MAX_MUSCLE_STRENGTH + ", was " + force);
        }
    }

    /**
     * Refuses a model version this program does not simulate, naming it: a file of a newer
     * program's model must not be replayed differently.
     */
    private static void checkModel(SettingValues.Value model) throws InvalidSettingException {
        for (ModelVersion version : ModelVersion.values()) {
            if (model.text().equals(version.key())) {
                return;
            }
        }
        String known = String.join(", ", Arrays.stream(ModelVersion.values()).map(ModelVersion::key).toList());
        if (model.origin().startsWith("--")) {
            throw new InvalidSettingException(model.origin(), "must be one of the model versions this program simulates, "
                    + known + "; was '" + Numbers.excerpt(model.text()) + "'");
        }
        throw new InvalidSettingException(model.origin(), "written for model version '"
                + Numbers.excerpt(model.text()) + "', but this program simulates model versions " + known
                + " only; replay or resume it with the program version that wrote it");
    }

    /** Every setting as the text a settings file holds; doubles as Java prints them, so they read back exactly. */
    public Map<Setting, String> toValues() {
        Map<Setting, String> values = new EnumMap<>(Setting.class);
        for (Setting setting : Setting.values()) {
            values.put(setting, setting.textIn(this));
        }
        return values;
    }

    /** This config as raw values from {@code origin}, e.g. to layer command-line options over it. */
    public SettingValues toSettingValues(String origin) {
        SettingValues values = SettingValues.empty();
        for (Map.Entry<Setting, String> e : toValues().entrySet()) {
            values = values.with(e.getKey(), e.getValue(), origin);
        }
        return values;
    }
}
