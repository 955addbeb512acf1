package net.geneticreanimation.io;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import java.util.function.BiConsumer;
import java.util.function.Function;
import net.geneticreanimation.brain.BrainLayout;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyPlan;
import net.geneticreanimation.creature.DriveParameter;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Keyed;
import net.geneticreanimation.creature.Medium;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.SensorKind;
import net.geneticreanimation.creature.Sensors;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.evolution.Algorithm;
import net.geneticreanimation.evolution.CrossoverKind;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.MutationKind;
import net.geneticreanimation.evolution.SelectionKind;
import net.geneticreanimation.sim.BehaviourSearch;
import net.geneticreanimation.sim.Descriptor;
import net.geneticreanimation.sim.Habitat;
import net.geneticreanimation.sim.ModelVersion;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Task;

/**
 * Every setting that affects a run's results, each declared once: its key (in
 * {@code config/default.properties}, {@code --config} files and {@code run.properties}; the
 * command-line option is {@code --key}), its type and range, its default, its help text, whether
 * the window has a field for it, how its value is read off a {@link RunConfig} and where it goes
 * when {@link RunConfig#from} builds one. Everything else is driven from here: the built-in
 * defaults, the checking of every settings file and field, {@code run.properties}, the
 * command-line options and the window's fields. The declaration order is the order in which
 * files list them. A joint drive's own parameters are declared by the drive
 * ({@link DriveParameter}) and become settings here, after {@link #JOINT}. Immutable and
 * thread-safe.
 *
 * <p>Adding a setting: declare it here (settings a first-model {@code run.properties} lacks
 * give {@link #valueBeforeItExisted}), with the component of the record it belongs to (such as
 * {@code PhysicsSettings}) that reads it, and regenerate {@code config/default.properties} (the
 * test that pins it prints the new text).
 *
 * @param <T> the type of its values
 */
public final class Setting<T> implements Keyed {
    /** Every setting, in declaration order: each constructor adds its own. */
    private static final List<Setting<?>> DECLARED = new ArrayList<>();

    /** A run's file without it is of model 1, from before model versions were recorded. */
    public static final Setting<ModelVersion> MODEL = new Setting<>("model", Group.MODEL,
            SettingType.Named.one(List.of(ModelVersion.values())), ModelVersion.NEWEST.key(), "VERSION", false,
            "What the program computes from the settings below, "
            + "beyond them: 2 (every box with a skin of 0.01 px, so that segments rest against each other and a "
            + "gap folds flat, as in the original engine) or 1 (jbox2d's own skin of 0.01 m, 0.5 px: every run "
            + "before model 2). A run replays and resumes with the model it was made with. See docs/model.md.",
            c -> c.physics().model(), (d, v) -> d.physics.model(v), "1");
    public static final Setting<Integer> GENERATIONS = new Setting<>("generations", Group.GA,
            new SettingType.Whole(1, RunConfig.MAX_GENERATIONS), "50", "N", true,
            "Generations to run, counting generation 0 (the first population).", RunConfig::generations,
            (d, v) -> d.generations = v);
    public static final Setting<Integer> POPULATION = new Setting<>("population", Group.GA,
            new SettingType.Whole(GaSettings.MIN_POPULATION, PopulationFile.MAX_POPULATION), "10", "N", true,
            "Individuals per generation.", c -> c.ga().populationSize(), (d, v) -> d.population = v);
    public static final Setting<Double> CROSSOVER_RATE = new Setting<>("crossover-rate", Group.GA,
            new SettingType.Decimal(0, 1), "0.7", "RATE", true,
            "Share of each new generation made by crossover.", c -> c.ga().crossoverRate(),
            (d, v) -> d.crossoverRate = v);
    public static final Setting<Double> MUTATION_RATE = new Setting<>("mutation-rate", Group.GA,
            new SettingType.Decimal(0, 1), "0.01", "RATE", true,
            "Probability that one weight is replaced by a new random one.", c -> c.ga().mutationRate(),
            (d, v) -> d.mutationRate = v);
    public static final Setting<Integer> TOURNAMENT_SIZE = new Setting<>("tournament-size", Group.GA,
            new SettingType.Whole(1, GaSettings.MAX_TOURNAMENT_SIZE), "3", "N", false,
            "Individuals drawn (with replacement) per tournament.", c -> c.ga().tournamentSize(),
            (d, v) -> d.tournamentSize = v);
    public static final Setting<Integer> ELITE = new Setting<>("elite", Group.GA,
            new SettingType.Whole(0, PopulationFile.MAX_POPULATION), "1", "N", false,
            "Fittest individuals copied unchanged into the next generation, at most the population.",
            c -> c.ga().eliteCount(), (d, v) -> d.elite = v);
    public static final Setting<Long> SEED = new Setting<>("seed", Group.GA, new SettingType.Seed(), "1", "SEED", true,
            "Seed of the run's single random source: the same seed gives the same run, bit for bit.", RunConfig::seed,
            (d, v) -> d.seed = v);

    public static final Setting<Integer> LIFESPAN = new Setting<>("lifespan", Group.SIMULATION,
            new SettingType.Whole(1, RunConfig.MAX_LIFESPAN), "4000", "STEPS", true,
            "Physics steps per creature (4000 steps = 66.7 s of simulated time at 1/60 s).", RunConfig::lifespan,
            (d, v) -> d.lifespan = v);
    public static final Setting<Double> METRES_PER_PIXEL = new Setting<>("metres-per-pixel", Group.SIMULATION,
            new SettingType.Decimal(PhysicsSettings.MIN_METRES_PER_PIXEL, PhysicsSettings.MAX_METRES_PER_PIXEL),
            "0.02", "M", false, "Metres per original pixel: a 20 x 10 px segment is a 0.4 x 0.2 m box.",
            c -> c.physics().metresPerPixel(), (d, v) -> d.physics.metresPerPixel(v));
    public static final Setting<Double> TIME_STEP = new Setting<>("time-step", Group.SIMULATION,
            new SettingType.Decimal(PhysicsSettings.MIN_TIME_STEP, PhysicsSettings.MAX_TIME_STEP),
            "0.016666666666666666", "SECONDS", false, "Fixed physics step, seconds (the original's 1/60 s).",
            c -> c.physics().timeStep(), (d, v) -> d.physics.timeStep(v));
    public static final Setting<Integer> VELOCITY_ITERATIONS = new Setting<>("velocity-iterations", Group.SIMULATION,
            new SettingType.Whole(1, PhysicsSettings.MAX_ITERATIONS), "20", "N", false,
            "jbox2d velocity solver iterations per step. The original's engine ran 20 iterations.",
            c -> c.physics().velocityIterations(), (d, v) -> d.physics.velocityIterations(v));
    public static final Setting<Integer> POSITION_ITERATIONS = new Setting<>("position-iterations", Group.SIMULATION,
            new SettingType.Whole(1, PhysicsSettings.MAX_ITERATIONS), "10", "N", false,
            "jbox2d position solver iterations per step.",
            c -> c.physics().positionIterations(), (d, v) -> d.physics.positionIterations(v));
    public static final Setting<Double> GRAVITY = new Setting<>("gravity", Group.SIMULATION,
            new SettingType.Decimal(0, PhysicsSettings.MAX_GRAVITY), "10", "PX_PER_S2", false,
            "Downward gravity in px/s^2 (the original's 10: a slow, floaty world).",
            c -> c.physics().gravity(), (d, v) -> d.physics.gravity(v));
    public static final Setting<Double> FRICTION = new Setting<>("friction", Group.SIMULATION,
            new SettingType.Decimal(0, PhysicsSettings.MAX_FRICTION), "0.2", "MU", false,
            "Friction of worm and ground (the original engine's default, 0.2).",
            c -> c.physics().friction(), (d, v) -> d.physics.friction(v));
    /** Every run before the setting existed had none: jbox2d's default, the original engine's. */
    public static final Setting<Double> RESTITUTION = new Setting<>("restitution", Group.SIMULATION,
            new SettingType.Decimal(0, 1), "0", "E", false,
            "Bounciness of worm and ground: the share of its speed a box keeps bouncing off (the original "
            + "engine's 0: no bounce; 1: a perfect bounce).",
            c -> c.physics().restitution(), (d, v) -> d.physics.restitution(v), "0");
    /** Runs from before the setting existed all used the revolute servo. */
    public static final Setting<JointKind> JOINT = new Setting<>("joint", Group.SIMULATION,
            SettingType.Named.one(List.of(JointKind.values())), "original", "KIND", true,
            "How each gap between two segments is joined and driven: " + JointKind.described()
            + "; see docs/model.md.", c -> c.physics().joint(), (d, v) -> d.physics.joint(v), "servo");
    /** Every joint drive's own parameters, as the drives declare them ({@link JointKind#parameters}). */
    private static final List<Setting<Double>> DRIVE_PARAMETERS = JointKind.allParameters().stream()
            .map(Setting::declaredBy).toList();
    public static final Setting<Double> JOINT_STRENGTH = new Setting<>("joint-strength", Group.SIMULATION,
            new SettingType.Decimal(PhysicsSettings.MIN_JOINT_STRENGTH, PhysicsSettings.MAX_JOINT_STRENGTH), "1",
            "FACTOR", false, "Multiplies the joints' strength: the original spring's constant (joint=original, "
            + "revolute-spring), the servo's torque cap (joint=servo) or the muscles' force cap (joint=muscle). 1 is "
            + "the original's.", c -> c.physics().jointStrength(), (d, v) -> d.physics.jointStrength(v), "1");
    public static final Setting<Boolean> STRENGTH_SCALES_WITH_GRAVITY = new Setting<>("strength-scales-with-gravity",
            Group.SIMULATION, new SettingType.Flag(), "false", "BOOLEAN", false, "Also multiply the joints' strength "
            + "by gravity / 10, so that a heavier world has proportionally stronger worms (the product with "
            + "joint-strength at most 10).", c -> c.physics().strengthScalesWithGravity(),
            (d, v) -> d.physics.strengthScalesWithGravity(v), "false");
    public static final Setting<Double> SETAE = new Setting<>("setae", Group.SIMULATION,
            new SettingType.Decimal(Setae.MIN_RATIO, Setae.MAX_RATIO), "1", "RATIO", false,
            "Bristles on the worm: the friction a segment meets sliding towards its tail over the friction sliding "
            + "towards its head, along its own axis (1: the original's ground, the same every way; 10: an "
            + "earthworm's rear-pointing setae).", c -> c.physics().setae(), (d, v) -> d.physics.setae(v), "1");
    public static final Setting<Boolean> CONTINUOUS_COLLISION = new Setting<>("continuous-collision", Group.SIMULATION,
            new SettingType.Flag(), "false", "BOOLEAN", false,
            "jbox2d continuous collision (time of impact). Off: the worm is too slow to tunnel, see docs.",
            c -> c.physics().continuousCollision(), (d, v) -> d.physics.continuousCollision(v));

    /** Every run before terrains existed lived on the original's flat ground, in air. */
    public static final Setting<Terrain> TERRAIN = new Setting<>("terrain", Group.SIMULATION,
            new SettingType.Ground(), "flat", "TERRAIN", false,
            "The ground: flat (the original's), a shipped terrain (" + String.join(", ",
            TerrainFile.SHIPPED.subList(1, TerrainFile.SHIPPED.size())) + ") or the path of a terrain file of your"
            + " own (docs/terrains.md). A run's files keep the whole terrain.",
            c -> c.physics().habitat().terrain(), (d, v) -> d.physics.terrain(v), "flat");
    public static final Setting<Habitat.Varies> TERRAIN_VARIES = new Setting<>("terrain-varies", Group.SIMULATION,
            SettingType.Named.one(Habitat.Varies.ALL), "never", "WHEN", false,
            "Whether each generation gets its own ground: " + Habitat.Varies.described()
            + "; only the terrain's random generators (hills, rough) change.",
            c -> c.physics().habitat().varies(), (d, v) -> d.physics.terrainVaries(v), "never");
    public static final Setting<Medium> MEDIUM = new Setting<>("medium", Group.SIMULATION,
            SettingType.Named.one(Medium.ALL), "air", "MEDIUM", false,
            "What the animal moves through: " + Medium.described() + " (docs/terrains.md).",
            c -> c.physics().habitat().medium(), (d, v) -> d.physics.medium(v), "air");
    public static final Setting<Double> DRAG = new Setting<>("drag", Group.SIMULATION,
            new SettingType.Decimal(0, Medium.MAX_DRAG), Double.toString(Habitat.DEFAULT_DRAG), "KG_PER_PX_S", false,
            "Water's viscous drag (medium=water): the force on a part's face per px/s of its speed into the water"
            + " and per px of its length.", c -> c.physics().habitat().drag(), (d, v) -> d.physics.drag(v),
            Double.toString(Habitat.DEFAULT_DRAG));
    public static final Setting<Task> TASK = new Setting<>("task", Group.SIMULATION,
            SettingType.Named.one(Task.ALL), "distance", "TASK", true,
            "What a life's fitness measures: " + Task.described() + " (docs/model.md).",
            c -> c.physics().task(), (d, v) -> d.physics.task(v), "distance");
    public static final Setting<Integer> FOLLOW_PERIOD = new Setting<>("follow-period", Group.SIMULATION,
            new SettingType.Whole(1, PhysicsSettings.MAX_FOLLOW_PERIOD), Integer.toString(Task.DEFAULT_FOLLOW_PERIOD),
            "STEPS", false, "task=follow only: steps between moves of the target to a seeded side.",
            c -> c.physics().followPeriod(), (d, v) -> d.physics.followPeriod(v),
            Integer.toString(Task.DEFAULT_FOLLOW_PERIOD));

    public static final Setting<BodyDefinition> BODY = new Setting<>("body", Group.BODY, new SettingType.Body(),
            "worm", "BODY", true,
            "The animal: worm (the original's, as many segments long as the segments setting says), a shipped "
            + "body (" + String.join(", ", BodyFile.SHIPPED.subList(1, BodyFile.SHIPPED.size()))
            + ") or the path of a body file of your own (docs/bodies.md). A run's files keep the whole body, so "
            + "the run replays even after the file changes.",
            c -> c.blueprint().body(), (d, v) -> d.body = v, "worm");
    public static final Setting<Integer> SEGMENTS = new Setting<>("segments", Group.BODY,
            new SettingType.Whole(BodyPlan.MIN_SEGMENTS, BodyPlan.MAX_SEGMENTS), "5", "N", true,
            "Segments of the worm (body=worm), each 20 x 10 px, 30 px apart; the rightmost is the front, whose "
            + "travel is the fitness. The original's worm has 5.",
            c -> c.blueprint().body().isWorm() ? c.blueprint().body().partCount() : BodyPlan.ORIGINAL.segments(),
            (d, v) -> d.segments = v, "5");
    public static final Setting<Boolean> EVOLVE_BODY = new Setting<>("evolve-body", Group.BODY, new SettingType.Flag(),
            "false", "BOOLEAN", true,
            "Evolve the body with the brain: each genome carries, after the weights, a width and a height gene "
            + "per part and a place gene per joint, which make its own body from the body above (each side from "
            + "half to one and a half times the start). See docs/evolving-bodies.md.",
            c -> c.blueprint().evolvesBody(), (d, v) -> d.evolveBody = v, "false");
    public static final Setting<List<SensorKind>> INPUTS = new Setting<>("inputs", Group.BODY,
            SettingType.Named.listOf(SensorKind.ALL), "height", "LIST", true,
            "What the brain senses each step, fed to its first nodes in this order: " + SensorKind.described()
            + ". See docs/model.md.", c -> c.blueprint().sensors().kinds(), (d, v) -> d.inputs = v, "height");
    public static final Setting<Integer> SINE_PERIOD = new Setting<>("sine-period", Group.BODY,
            new SettingType.Whole(Sensors.MIN_SINE_PERIOD, Sensors.MAX_SINE_PERIOD),
            Integer.toString(Sensors.DEFAULT_SINE_PERIOD), "STEPS", true,
            "Period of the sine input in physics steps (60 steps = 1 s); used when inputs lists sine.",
            c -> c.blueprint().sensors().sinePeriodSteps(), (d, v) -> d.sinePeriod = v,
            Integer.toString(Sensors.DEFAULT_SINE_PERIOD));
    public static final Setting<Integer> FREE_NODES = new Setting<>("free-nodes", Group.BODY,
            new SettingType.Whole(0, BrainLayout.MAX_FREE_NODES), "1", "N", true,
            "Brain nodes beyond those the inputs and joints need (nodes = max(inputs, joints) + free-nodes; the "
            + "original's 1 gives its 5 nodes). Every node connects to every node.",
            c -> c.blueprint().freeNodes(), (d, v) -> d.freeNodes = v, "1");

    /** Runs from before the setting existed all used the original's tournament. */
    public static final Setting<Choice<SelectionKind>> SELECTION = new Setting<>("selection", Group.SEARCH,
            SettingType.Named.one(Choice.all(SelectionKind.values(), SelectionKind::key)), "tournament", "KIND", false,
            "How parents (and the copies that fill up a generation) are picked: "
            + Keyed.described(Choice.all(SelectionKind.values(), SelectionKind::key), c -> c.value().description(),
            " or ") + ".", c -> Choice.of(c.ga().selection(), SelectionKind::key), (d, v) -> d.selection = v,
            "tournament");
    /** Runs from before the setting existed all used the original's one cut. */
    public static final Setting<Choice<CrossoverKind>> CROSSOVER = new Setting<>("crossover", Group.SEARCH,
            SettingType.Named.one(Choice.all(CrossoverKind.values(), CrossoverKind::key)), "one-point", "KIND", false,
            "How two parents make a child: "
            + Keyed.described(Choice.all(CrossoverKind.values(), CrossoverKind::key), c -> c.value().description(),
            " or ") + ".", c -> Choice.of(c.ga().crossover(), CrossoverKind::key), (d, v) -> d.crossover = v,
            "one-point");
    /** Runs from before the setting existed all used the original's uniform reset. */
    public static final Setting<Choice<MutationKind>> MUTATION = new Setting<>("mutation", Group.SEARCH,
            SettingType.Named.one(Choice.all(MutationKind.values(), MutationKind::key)), "uniform", "KIND", false,
            "How a weight that mutation-rate picks changes: "
            + Keyed.described(Choice.all(MutationKind.values(), MutationKind::key), c -> c.value().description(),
            " or ") + ".", c -> Choice.of(c.ga().mutation(), MutationKind::key), (d, v) -> d.mutation = v,
            "uniform");
    /** Every run before the setting existed mutated uniformly, which does not read it. */
    public static final Setting<Double> MUTATION_SIGMA = new Setting<>("mutation-sigma", Group.SEARCH,
            new SettingType.Decimal(0, MutationKind.MAX_SIGMA), Double.toString(GaSettings.DEFAULT_MUTATION_SIGMA),
            "SIGMA", false, "Standard deviation of the Gaussian mutation's step (mutation=gaussian), above 0.",
            c -> c.ga().mutationSigma(), (d, v) -> d.mutationSigma = v,
            Double.toString(GaSettings.DEFAULT_MUTATION_SIGMA));
    /** Runs from before the setting existed all used the original's genetic algorithm. */
    public static final Setting<Choice<Algorithm>> ALGORITHM = new Setting<>("algorithm", Group.SEARCH,
            SettingType.Named.one(Choice.all(Algorithm.values(), Algorithm::key)), "ga", "NAME", false,
            "The search that breeds each generation: "
            + Keyed.described(Choice.all(Algorithm.values(), Algorithm::key), c -> c.value().description(), " or ")
            + ". See docs/search.md.", c -> Choice.of(c.ga().algorithm(), Algorithm::key), (d, v) -> d.algorithm = v,
            "ga");
    /** Every run before the setting existed used the GA, which does not read it. */
    public static final Setting<Double> CMA_ES_SIGMA = new Setting<>("cma-es-sigma", Group.SEARCH,
            new SettingType.Decimal(0, GaSettings.MAX_CMA_SIGMA), Double.toString(GaSettings.DEFAULT_CMA_SIGMA),
            "SIGMA", false, "CMA-ES's first step size (algorithm=cma-es), in gene units, above 0.",
            c -> c.ga().cmaSigma(), (d, v) -> d.cmaSigma = v, Double.toString(GaSettings.DEFAULT_CMA_SIGMA));
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<List<Descriptor>> DESCRIPTORS = new Setting<>("descriptors", Group.SEARCH,
            SettingType.Named.listOf(Descriptor.ALL), "airborne,turns", "LIST", false,
            "The behaviour descriptors novelty search and MAP-Elites breed by, after the start: "
            + Keyed.described(Descriptor.ALL.subList(0, 6), d -> d.help() + ", " + d.unit() + " in [" + d.low() + ", "
            + d.high() + "]", ", ") + " .. duty-" + Descriptor.MAX_FOOT + ". See docs/search.md.",
            c -> c.behaviour().descriptors(), (d, v) -> d.descriptors = v, "airborne,turns");
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Integer> NOVELTY_K = new Setting<>("novelty-k", Group.SEARCH,
            new SettingType.Whole(1, BehaviourSearch.MAX_NOVELTY_K), Integer.toString(BehaviourSearch.DEFAULT_NOVELTY_K),
            "K", false, "Novelty search's neighbours (algorithm=novelty): a life's novelty is the mean distance of its"
            + " descriptors, each scaled by its range, to the k nearest in the archive and its generation.",
            c -> c.behaviour().noveltyK(), (d, v) -> d.noveltyK = v, Integer.toString(BehaviourSearch.DEFAULT_NOVELTY_K));
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Double> NOVELTY_THRESHOLD = new Setting<>("novelty-threshold", Group.SEARCH,
            new SettingType.Decimal(0, BehaviourSearch.MAX_NOVELTY_THRESHOLD),
            Double.toString(BehaviourSearch.DEFAULT_NOVELTY_THRESHOLD), "NOVELTY", false,
            "The novelty above which a life enters the novelty archive (algorithm=novelty), in range-scaled units.",
            c -> c.behaviour().noveltyThreshold(), (d, v) -> d.noveltyThreshold = v,
            Double.toString(BehaviourSearch.DEFAULT_NOVELTY_THRESHOLD));
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Integer> MAP_RESOLUTION = new Setting<>("map-resolution", Group.SEARCH,
            new SettingType.Whole(1, BehaviourSearch.MAX_MAP_RESOLUTION),
            Integer.toString(BehaviourSearch.DEFAULT_MAP_RESOLUTION), "CELLS", false,
            "MAP-Elites' cells per descriptor (algorithm=map-elites), each descriptor's range cut into equal cells.",
            c -> c.behaviour().mapResolution(), (d, v) -> d.mapResolution = v,
            Integer.toString(BehaviourSearch.DEFAULT_MAP_RESOLUTION));
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Boolean> MAP_CROSSOVER = new Setting<>("map-crossover", Group.SEARCH,
            new SettingType.Flag(), "false", "BOOLEAN", false,
            "Whether MAP-Elites crosses two random elites (with the crossover setting) before mutating the child"
            + " (algorithm=map-elites); else it mutates one.",
            c -> c.behaviour().mapCrossover(), (d, v) -> d.mapCrossover = v, "false");

    private static final List<Setting<?>> ALL = Collections.unmodifiableList(DECLARED);

    /** The sections of {@code config/default.properties}, in order. */
    public enum Group {
        MODEL("Model version"),
        GA("Genetic algorithm (the original's defaults)"),
        SIMULATION("Simulation"),
        BODY("Body and brain (the original's 5-segment worm and 5-node brain by default)"),
        SEARCH("Search: the algorithm and the GA's operators (the original's by default; docs/search.md)");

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
    private final SettingType<T> type;
    private final String defaultText;
    private final String paramLabel;
    private final boolean inWindow;
    private final String help;
    private final Function<RunConfig, T> valueIn;
    private final BiConsumer<RunConfig.Draft, T> into;
    private final String valueBeforeItExisted;

    private Setting(String key, Group group, SettingType<T> type, String defaultText, String paramLabel,
                    boolean inWindow, String help, Function<RunConfig, T> valueIn, BiConsumer<RunConfig.Draft, T> into) {
        this(key, group, type, defaultText, paramLabel, inWindow, help, valueIn, into, null);
    }

    private Setting(String key, Group group, SettingType<T> type, String defaultText, String paramLabel,
                    boolean inWindow, String help, Function<RunConfig, T> valueIn, BiConsumer<RunConfig.Draft, T> into,
                    String valueBeforeItExisted) {
        this.key = key;
        this.group = group;
        this.type = type;
        this.defaultText = defaultText;
        this.paramLabel = paramLabel;
        this.inWindow = inWindow;
        this.help = help;
        this.valueIn = valueIn;
        this.into = into;
        this.valueBeforeItExisted = valueBeforeItExisted;
        DECLARED.add(this);
    }

    /** The setting of a joint drive's parameter, as the drive declares it. */
    private static Setting<Double> declaredBy(DriveParameter parameter) {
        return new Setting<>(parameter.key(), Group.SIMULATION, new SettingType.Decimal(parameter.min(),
                parameter.max()), parameter.defaultText(), parameter.paramLabel(), false, parameter.help(),
                c -> c.physics().drives().get(parameter), (d, v) -> d.physics.drive(parameter, v),
                parameter.inFirstModel() ? null : parameter.defaultText());
    }

    /** Every setting, in declaration order: the order of files and help. */
    public static List<Setting<?>> values() {
        return ALL;
    }

    /** The setting with this key, if any. */
    public static Optional<Setting<?>> ofKey(String key) {
        return Keyed.byKey(ALL, key);
    }

    /** The setting of a joint drive's parameter. */
    public static Setting<Double> of(DriveParameter parameter) {
        return DRIVE_PARAMETERS.stream().filter(setting -> setting.key.equals(parameter.key())).findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no joint kind declares " + parameter.key()));
    }

    @Override
    public String key() {
        return key;
    }

    public Group group() {
        return group;
    }

    public SettingType<T> type() {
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
    public T parse(SettingValues.Value value) throws InvalidSettingException {
        return type.parse(key, value.text(), value.origin());
    }

    /** Checks {@code value} and puts it where it belongs in {@code draft}. */
    void parseInto(SettingValues.Value value, RunConfig.Draft draft) throws InvalidSettingException {
        into.accept(draft, parse(value));
    }

    @Override
    public String toString() {
        return key;
    }
}
