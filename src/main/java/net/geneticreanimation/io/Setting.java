package net.geneticreanimation.io;

import java.util.List;
import java.util.function.Function;
import net.geneticreanimation.brain.BrainLayout;
import net.geneticreanimation.creature.BodyPlan;
import net.geneticreanimation.creature.SensorKind;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.creature.Sensors;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.sim.ModelVersion;
import net.geneticreanimation.sim.PhysicsSettings;

/**
 * Every setting that affects a run's results, each declared once: its key (in
 * {@code config/default.properties}, {@code --config} files and {@code run.properties}; the
 * command-line option is {@code --key}), its type and range, its default, its help text, whether
 * the window has a field for it, and how its value is read off a {@link RunConfig}. Everything
 * else is driven from here: the built-in defaults, the checking of every settings file and
 * field, {@code run.properties}, the command-line options and the window's fields. The
 * declaration order is the order in which files list them.
 *
 * <p>Adding a setting: declare it here (settings a first-model {@code run.properties} lacks
 * give {@link #valueBeforeItExisted}), then use it where {@link RunConfig#from} builds the value it
 * belongs to, and regenerate {@code config/default.properties} (the test that pins it prints
 * the new text).
 */
public enum Setting {
    /** A run's file without it is of model 1, from before model versions were recorded. */
    MODEL("model", Group.MODEL, SettingType.Named.one(List.of(ModelVersion.values()), ModelVersion::key),
            ModelVersion.NEWEST.key(), "VERSION", false, "What the program computes from the settings below, "
            + "beyond them: 2 (every box with a skin of 0.01 px, so that segments rest against each other and a "
            + "gap folds flat, as in the original engine) or 1 (jbox2d's own skin of 0.01 m, 0.5 px: every run "
            + "before model 2). A run replays and resumes with the model it was made with. See docs/model.md.",
            c -> c.physics().model(), "1"),
    GENERATIONS("generations", Group.GA, new SettingType.Whole(1, RunConfig.MAX_GENERATIONS), "50", "N", true,
            "Generations to run, counting generation 0 (the first population).", RunConfig::generations),
    POPULATION("population", Group.GA, new SettingType.Whole(GaSettings.MIN_POPULATION, PopulationFile.MAX_POPULATION),
            "10", "N", true, "Individuals per generation.", c -> c.ga().populationSize()),
    CROSSOVER_RATE("crossover-rate", Group.GA, new SettingType.Decimal(0, 1), "0.7", "RATE", true,
            "Share of each new generation made by crossover.", c -> c.ga().crossoverRate()),
    MUTATION_RATE("mutation-rate", Group.GA, new SettingType.Decimal(0, 1), "0.01", "RATE", true,
            "Probability that one weight is replaced by a new random one.", c -> c.ga().mutationRate()),
    TOURNAMENT_SIZE("tournament-size", Group.GA, new SettingType.Whole(1, GaSettings.MAX_TOURNAMENT_SIZE), "3", "N",
            false, "Individuals drawn (with replacement) per tournament.", c -> c.ga().tournamentSize()),
    ELITE("elite", Group.GA, new SettingType.Whole(0, PopulationFile.MAX_POPULATION), "1", "N", false,
            "Fittest individuals copied unchanged into the next generation, at most the population.",
            c -> c.ga().eliteCount()),
    SEED("seed", Group.GA, new SettingType.Seed(), "1", "SEED", true,
            "Seed of the run's single random source: the same seed gives the same run, bit for bit.", RunConfig::seed),

    LIFESPAN("lifespan", Group.SIMULATION, new SettingType.Whole(1, RunConfig.MAX_LIFESPAN), "4000", "STEPS", true,
            "Physics steps per creature (4000 steps = 66.7 s of simulated time at 1/60 s).", RunConfig::lifespan),
    METRES_PER_PIXEL("metres-per-pixel", Group.SIMULATION, new SettingType.Decimal(
            PhysicsSettings.MIN_METRES_PER_PIXEL, PhysicsSettings.MAX_METRES_PER_PIXEL), "0.02", "M", false,
            "Metres per original pixel: a 20 x 10 px segment is a 0.4 x 0.2 m box.",
            c -> c.physics().metresPerPixel()),
    TIME_STEP("time-step", Group.SIMULATION, new SettingType.Decimal(PhysicsSettings.MIN_TIME_STEP,
            PhysicsSettings.MAX_TIME_STEP), "0.016666666666666666", "SECONDS", false,
            "Fixed physics step, seconds (the original's 1/60 s).", c -> c.physics().timeStep()),
    VELOCITY_ITERATIONS("velocity-iterations", Group.SIMULATION, new SettingType.Whole(1,
            PhysicsSettings.MAX_ITERATIONS), "20", "N", false,
            "jbox2d velocity solver iterations per step. The original's engine ran 20 iterations.",
            c -> c.physics().velocityIterations()),
    POSITION_ITERATIONS("position-iterations", Group.SIMULATION, new SettingType.Whole(1,
            PhysicsSettings.MAX_ITERATIONS), "10", "N", false, "jbox2d position solver iterations per step.",
            c -> c.physics().positionIterations()),
    GRAVITY("gravity", Group.SIMULATION, new SettingType.Decimal(0, PhysicsSettings.MAX_GRAVITY), "10", "PX_PER_S2",
            false, "Downward gravity in px/s^2 (the original's 10: a slow, floaty world).",
            c -> c.physics().gravity()),
    FRICTION("friction", Group.SIMULATION, new SettingType.Decimal(0, PhysicsSettings.MAX_FRICTION), "0.2", "MU",
            false, "Friction of worm and ground (the original engine's default, 0.2).", c -> c.physics().friction()),
    /** Runs from before the setting existed all used the revolute servo. */
    JOINT("joint", Group.SIMULATION, SettingType.Named.one(List.of(JointKind.values()), JointKind::key), "original", "KIND",
            true, "How each gap between two segments is joined and driven: original (the 2009 program's joint, a "
            + "10 px rod plus a spring impulse that turns the rod), servo (a revolute joint whose motor is a stiff "
            + "servo on the angle between the segments), revolute-spring (a revolute joint whose motor pushes with "
            + "the original spring's torque) or muscle (two muscles per gap, along the top and the bottom edge, "
            + "each a bounded spring towards a rest length its own brain output sets, so that the worm bends and "
            + "changes its length); see docs/model.md.", c -> c.physics().joint(), "servo"),
    SERVO_GAIN("servo-gain", Group.SIMULATION, new SettingType.Decimal(PhysicsSettings.MIN_SERVO_GAIN,
            PhysicsSettings.MAX_SERVO_GAIN), "5", "PER_S", false,
            "joint=servo only: motor speed = gain x (rest angle - joint angle), in 1/s.",
            c -> c.physics().servoGain()),
    SERVO_MAX_TORQUE("servo-max-torque", Group.SIMULATION, new SettingType.Decimal(PhysicsSettings.MIN_SERVO_TORQUE,
            PhysicsSettings.MAX_SERVO_TORQUE), "785.3981633974483", "TORQUE", false,
            "joint=servo only: torque cap in kg px^2/s^2: the original spring (constant 500) at its largest push, "
            + "500 x pi/2.",
            c -> c.physics().servoMaxTorque()),
    JOINT_STRENGTH("joint-strength", Group.SIMULATION, new SettingType.Decimal(PhysicsSettings.MIN_JOINT_STRENGTH,
            PhysicsSettings.MAX_JOINT_STRENGTH), "1", "FACTOR", false,
            "Multiplies the joints' strength: the original spring's constant (joint=original, revolute-spring), "
            + "the servo's torque cap (joint=servo) or the muscles' force cap (joint=muscle). 1 is the original's.",
            c -> c.physics().jointStrength(), "1"),
    STRENGTH_SCALES_WITH_GRAVITY("strength-scales-with-gravity", Group.SIMULATION, new SettingType.Flag(), "false",
            "BOOLEAN", false, "Also multiply the joints' strength by gravity / 10, so that a heavier world has "
            + "proportionally stronger worms (the product with joint-strength at most 10).", c -> c.physics().strengthScalesWithGravity(), "false"),
    /** No run before the setting existed had muscles, so its value then is the default, which nothing read. */
    MUSCLE_STRENGTH("muscle-strength", Group.SIMULATION, new SettingType.Decimal(PhysicsSettings.MIN_MUSCLE_STRENGTH,
            PhysicsSettings.MAX_MUSCLE_STRENGTH), "78.53981633974483", "FORCE", false,
            "joint=muscle only: the largest force of one muscle, pulling or pushing, in kg px/s^2, times "
            + "joint-strength: the servo's torque cap over the 10 px between the two muscles of a gap, so that "
            + "bending pushes as hard as the original spring at its largest.", c -> c.physics().muscleStrength(),
            "78.53981633974483"),
    SETAE("setae", Group.SIMULATION, new SettingType.Decimal(Setae.MIN_RATIO, Setae.MAX_RATIO), "1", "RATIO", false,
            "Bristles on the worm: the friction a segment meets sliding towards its tail over the friction sliding "
            + "towards its head, along its own axis (1: the original's ground, the same every way; 10: an "
            + "earthworm's rear-pointing setae).", c -> c.physics().setae(), "1"),
    CONTINUOUS_COLLISION("continuous-collision", Group.SIMULATION, new SettingType.Flag(), "false", "BOOLEAN", false,
            "jbox2d continuous collision (time of impact). Off: the worm is too slow to tunnel, see docs.",
            c -> c.physics().continuousCollision()),

    SEGMENTS("segments", Group.BODY, new SettingType.Whole(BodyPlan.MIN_SEGMENTS, BodyPlan.MAX_SEGMENTS), "5", "N",
            true, "Segments of the worm, each 20 x 10 px, 30 px apart; the rightmost is the front, whose travel is "
            + "the fitness. The original's worm has 5.", c -> c.blueprint().body().segments(), "5"),
    INPUTS("inputs", Group.BODY, SettingType.Named.listOf(SensorKind.ALL, SensorKind::key), "height", "LIST", true,
            "What the brain senses each step, fed to its first nodes in this order: height (per joint, the "
            + "original's height differences), angles (per joint, its bend), contact (per segment, touching the "
            + "ground), heading (the body axis as cos and sin), sine (a clock of period sine-period). See "
            + "docs/model.md.", c -> c.blueprint().sensors().kinds(), "height"),
    SINE_PERIOD("sine-period", Group.BODY, new SettingType.Whole(Sensors.MIN_SINE_PERIOD, Sensors.MAX_SINE_PERIOD),
            Integer.toString(Sensors.DEFAULT_SINE_PERIOD), "STEPS", true,
            "Period of the sine input in physics steps (60 steps = 1 s); used when inputs lists sine.",
            c -> c.blueprint().sensors().sinePeriodSteps(), Integer.toString(Sensors.DEFAULT_SINE_PERIOD)),
    FREE_NODES("free-nodes", Group.BODY, new SettingType.Whole(0, BrainLayout.MAX_FREE_NODES), "1", "N", true,
            "Brain nodes beyond those the inputs and joints need (nodes = max(inputs, joints) + free-nodes; the "
            + "original's 1 gives its 5 nodes). Every node connects to every node.",
            c -> c.blueprint().freeNodes(), "1");

    /** The sections of {@code config/default.properties}, in order. */
    public enum Group {
        MODEL("Model version"),
        GA("Genetic algorithm (the original's defaults)"),
        SIMULATION("Simulation"),
        BODY("Body and brain (the original's 5-segment worm and 5-node brain by default)");

        private final String title;

        Group(String title) {
            this.title = title;
        }

        public String title() {
            return title;
        }
    }

    private final String key;
    private final Group group;
    private final SettingType type;
    private final String defaultText;
    private final String paramLabel;
    private final boolean inWindow;
    private final String help;
    private final Function<RunConfig, Object> valueIn;
    private final String valueBeforeItExisted;

    Setting(String key, Group group, SettingType type, String defaultText, String paramLabel, boolean inWindow,
            String help, Function<RunConfig, Object> valueIn) {
        this(key, group, type, defaultText, paramLabel, inWindow, help, valueIn, null);
    }

    Setting(String key, Group group, SettingType type, String defaultText, String paramLabel, boolean inWindow,
            String help, Function<RunConfig, Object> valueIn, String valueBeforeItExisted) {
        this.key = key;
        this.group = group;
        this.type = type;
        this.defaultText = defaultText;
        this.paramLabel = paramLabel;
        this.inWindow = inWindow;
        this.help = help;
        this.valueIn = valueIn;
        this.valueBeforeItExisted = valueBeforeItExisted;
    }

    public String key() {
        return key;
    }

    public Group group() {
        return group;
    }

    public SettingType type() {
        return type;
    }

    /** The built-in default, as a settings file writes it. */
    public String defaultText() {
        return defaultText;
    }

    /** The placeholder for the value in help, e.g. {@code N}. */
    public String paramLabel() {
        return paramLabel;
    }

    /** Whether the window has a field for it (the others come from the defaults or a {@code --config} file). */
    public boolean inWindow() {
        return inWindow;
    }

    /** What it means, in a sentence or two. */
    public String help() {
        return help;
    }

    /**
     * The value a {@code run.properties} without this setting means: the behaviour from before
     * the setting existed. Null for the settings every run's file holds, so that a file lacking
     * one is refused rather than silently completed.
     */
    public String valueBeforeItExisted() {
        return valueBeforeItExisted;
    }

    /** This setting's value in {@code config}, as a settings file writes it. */
    public String textIn(RunConfig config) {
        return type.format(valueIn.apply(config));
    }

    /** The value of {@code value}'s text, checked: an error names its origin. */
    Object parse(SettingValues.Value value) throws InvalidSettingException {
        return type.parse(key, value.text(), value.origin());
    }

    /** The setting with this key, or null. */
    public static Setting ofKey(String key) {
        for (Setting setting : values()) {
            if (setting.key.equals(key)) {
                return setting;
            }
        }
        return null;
    }
}
