package net.geneticreanimation.io;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import java.util.function.BiConsumer;
import java.util.function.Function;
import net.geneticreanimation.sim.TaskParameters;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.brain.BrainLayout;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.DriveParameter;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Medium;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.SensorKind;
import net.geneticreanimation.creature.Sensors;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.creature.Surface;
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
 * Every setting that affects a run's results. Each is declared once, by or beside the record or
 * component that owns it, as a {@link Parameter} (such as {@link Surface#RESTITUTION} or
 * {@link GaSettings#POPULATION}: its key, range, default, placeholder, help and window label),
 * which the owner's own checks call too; a joint drive's parameters are declared by the drive
 * ({@link DriveParameter}) and become settings here, after {@link #JOINT}. Here each gets what
 * the owner cannot know: its section in files, its type for parsing, whether the window has a
 * field for it, how its value is read off a {@link RunConfig}, where it goes when
 * {@link RunConfig#from} builds one, and the value runs from before it existed meant.
 * Everything else is driven from these: the built-in defaults, the checking of every settings
 * file and field, {@code run.properties}, the command-line options and the window's fields. The
 * order here is the order in which files list them. Immutable and thread-safe.
 *
 * <p>Adding a setting: declare it beside its owner, give it a constant here (settings a
 * first-model {@code run.properties} lacks give {@link #valueBeforeItExisted}) and a place in
 * the owner's builder, and regenerate {@code config/default.properties} (the test that pins it
 * prints the new text). A rule between settings belongs to the record that holds them (such as
 * {@link PhysicsSettings#problem}), returning a {@link net.geneticreanimation.base.Refusal}.
 *
 * @param <T> the type of its values
 */
public final class Setting<T> implements Keyed {
    /** Every setting, in declaration order: each constructor adds its own. */
    private static final List<Setting<?>> DECLARED = new ArrayList<>();
    /** The value before it existed of a setting that every run's file holds: none. */
    private static final String IN_EVERY_RUN = null;

    /** A run's file without it is of model 1, from before model versions were recorded. */
    public static final Setting<ModelVersion> MODEL = typed(ModelVersion.MODEL, Group.MODEL,
            SettingType.Named.one(List.of(ModelVersion.values())), false, c -> c.physics().model(),
            (d, v) -> d.physics.model(v), "1");
    public static final Setting<Integer> GENERATIONS = whole(RunConfig.GENERATIONS, Group.GA, true,
            RunConfig::generations, (d, v) -> d.generations = v, IN_EVERY_RUN);
    public static final Setting<Integer> POPULATION = whole(GaSettings.POPULATION, Group.GA, true,
            c -> c.ga().populationSize(), (d, v) -> d.ga.populationSize(v), IN_EVERY_RUN);
    public static final Setting<Double> CROSSOVER_RATE = decimal(GaSettings.CROSSOVER_RATE, Group.GA, true,
            c -> c.ga().crossoverRate(), (d, v) -> d.ga.crossoverRate(v), IN_EVERY_RUN);
    public static final Setting<Double> MUTATION_RATE = decimal(GaSettings.MUTATION_RATE, Group.GA, true,
            c -> c.ga().mutationRate(), (d, v) -> d.ga.mutationRate(v), IN_EVERY_RUN);
    public static final Setting<Integer> TOURNAMENT_SIZE = whole(GaSettings.TOURNAMENT_SIZE, Group.GA, false,
            c -> c.ga().tournamentSize(), (d, v) -> d.ga.tournamentSize(v), IN_EVERY_RUN);
    public static final Setting<Integer> ELITE = whole(GaSettings.ELITE, Group.GA, false,
            c -> c.ga().eliteCount(), (d, v) -> d.ga.eliteCount(v), IN_EVERY_RUN);
    public static final Setting<Long> SEED = typed(RunConfig.SEED, Group.GA, new SettingType.Seed(), true,
            RunConfig::seed, (d, v) -> d.seed = v, IN_EVERY_RUN);

    public static final Setting<Integer> LIFESPAN = whole(RunConfig.LIFESPAN, Group.SIMULATION, true,
            RunConfig::lifespan, (d, v) -> d.lifespan = v, IN_EVERY_RUN);
    public static final Setting<Double> METRES_PER_PIXEL = decimal(PhysicsSettings.METRES_PER_PIXEL, Group.SIMULATION,
            false, c -> c.physics().metresPerPixel(), (d, v) -> d.physics.metresPerPixel(v), IN_EVERY_RUN);
    public static final Setting<Double> TIME_STEP = decimal(PhysicsSettings.TIME_STEP, Group.SIMULATION, false,
            c -> c.physics().timeStep(), (d, v) -> d.physics.timeStep(v), IN_EVERY_RUN);
    public static final Setting<Integer> VELOCITY_ITERATIONS = whole(PhysicsSettings.VELOCITY_ITERATIONS,
            Group.SIMULATION, false, c -> c.physics().velocityIterations(),
            (d, v) -> d.physics.velocityIterations(v), IN_EVERY_RUN);
    public static final Setting<Integer> POSITION_ITERATIONS = whole(PhysicsSettings.POSITION_ITERATIONS,
            Group.SIMULATION, false, c -> c.physics().positionIterations(),
            (d, v) -> d.physics.positionIterations(v), IN_EVERY_RUN);
    public static final Setting<Double> GRAVITY = decimal(PhysicsSettings.GRAVITY, Group.SIMULATION, false,
            c -> c.physics().gravity(), (d, v) -> d.physics.gravity(v), IN_EVERY_RUN);
    public static final Setting<Double> FRICTION = decimal(Surface.FRICTION, Group.SIMULATION, false,
            c -> c.physics().friction(), (d, v) -> d.physics.friction(v), IN_EVERY_RUN);
    /** Every run before the setting existed had none: jbox2d's default, the original engine's. */
    public static final Setting<Double> RESTITUTION = decimal(Surface.RESTITUTION, Group.SIMULATION, false,
            c -> c.physics().restitution(), (d, v) -> d.physics.restitution(v), "0");
    /** Runs from before the setting existed all used the revolute servo. */
    public static final Setting<JointKind> JOINT = typed(Blueprint.JOINT, Group.SIMULATION,
            SettingType.Named.one(List.of(JointKind.values())), true, c -> c.physics().joint(),
            (d, v) -> d.physics.joint(v), "servo");
    /** Every joint drive's own parameters, as the drives declare them ({@link JointKind#parameters}). */
    private static final List<Setting<Double>> DRIVE_PARAMETERS = JointKind.allParameters().stream()
            .map(Setting::declaredBy).toList();
    public static final Setting<Double> JOINT_STRENGTH = decimal(PhysicsSettings.JOINT_STRENGTH, Group.SIMULATION,
            false, c -> c.physics().jointStrength(), (d, v) -> d.physics.jointStrength(v), "1");
    public static final Setting<Boolean> STRENGTH_SCALES_WITH_GRAVITY = typed(
            PhysicsSettings.STRENGTH_SCALES_WITH_GRAVITY, Group.SIMULATION, new SettingType.Flag(), false,
            c -> c.physics().strengthScalesWithGravity(), (d, v) -> d.physics.strengthScalesWithGravity(v), "false");
    public static final Setting<Double> SETAE = decimal(Setae.SETAE, Group.SIMULATION, false,
            c -> c.physics().setae(), (d, v) -> d.physics.setae(v), "1");
    public static final Setting<Boolean> CONTINUOUS_COLLISION = typed(PhysicsSettings.CONTINUOUS_COLLISION,
            Group.SIMULATION, new SettingType.Flag(), false, c -> c.physics().continuousCollision(),
            (d, v) -> d.physics.continuousCollision(v), IN_EVERY_RUN);

    /** Every run before terrains existed lived on the original's flat ground, in air. */
    public static final Setting<Terrain> TERRAIN = typed(TerrainFile.TERRAIN, Group.SIMULATION,
            new SettingType.Ground(), false, c -> c.physics().habitat().terrain(), (d, v) -> d.physics.terrain(v),
            "flat");
    public static final Setting<Habitat.Varies> TERRAIN_VARIES = typed(Habitat.TERRAIN_VARIES, Group.SIMULATION,
            SettingType.Named.one(Habitat.Varies.ALL), false, c -> c.physics().habitat().varies(),
            (d, v) -> d.physics.terrainVaries(v), "never");
    public static final Setting<Medium> MEDIUM = typed(Habitat.MEDIUM, Group.SIMULATION,
            SettingType.Named.one(Medium.ALL), false, c -> c.physics().habitat().medium(),
            (d, v) -> d.physics.medium(v), "air");
    public static final Setting<Double> DRAG = decimal(Habitat.DRAG, Group.SIMULATION, false,
            c -> c.physics().habitat().drag(), (d, v) -> d.physics.drag(v), Habitat.DRAG.defaultText());
    public static final Setting<Task> TASK = typed(TaskParameters.TASK, Group.SIMULATION,
            SettingType.Named.one(Task.ALL), true, c -> c.physics().task(), (d, v) -> d.physics.task(v), "distance");
    public static final Setting<Integer> FOLLOW_PERIOD = whole(TaskParameters.FOLLOW_PERIOD, Group.SIMULATION,
            false, c -> c.physics().followPeriod(), (d, v) -> d.physics.followPeriod(v),
            TaskParameters.FOLLOW_PERIOD.defaultText());
    public static final Setting<Long> FOLLOW_SEED = typed(TaskParameters.FOLLOW_SEED, Group.SIMULATION,
            new SettingType.Seed(), false, c -> c.physics().followSeed(), (d, v) -> d.physics.followSeed(v),
            TaskParameters.FOLLOW_SEED.defaultText());
    public static final Setting<Habitat.Varies> FOLLOW_VARIES = typed(TaskParameters.FOLLOW_VARIES, Group.SIMULATION,
            SettingType.Named.one(Habitat.Varies.ALL), false, c -> c.physics().followVaries(),
            (d, v) -> d.physics.followVaries(v), "never");

    public static final Setting<BodyDefinition> BODY = typed(BodyFile.BODY, Group.BODY, new SettingType.Body(), true,
            c -> c.blueprint().body(), (d, v) -> d.body = v, "worm");
    public static final Setting<Integer> SEGMENTS = whole(BodyDefinition.SEGMENTS, Group.BODY, true,
            c -> c.blueprint().body().isWorm() ? c.blueprint().body().partCount() : BodyDefinition.WORM.partCount(),
            (d, v) -> d.segments = v, "5");
    public static final Setting<Boolean> EVOLVE_BODY = typed(Blueprint.EVOLVE_BODY, Group.BODY,
            new SettingType.Flag(), true, c -> c.blueprint().evolvesBody(), (d, v) -> d.blueprint.evolvesBody(v),
            "false");
    public static final Setting<List<SensorKind>> INPUTS = typed(Sensors.INPUTS, Group.BODY,
            SettingType.Named.listOf(SensorKind.ALL), true, c -> c.blueprint().sensors().kinds(),
            (d, v) -> d.inputs = v, "height");
    public static final Setting<Integer> SINE_PERIOD = whole(Sensors.SINE_PERIOD, Group.BODY, true,
            c -> c.blueprint().sensors().sinePeriodSteps(), (d, v) -> d.sinePeriod = v,
            Sensors.SINE_PERIOD.defaultText());
    public static final Setting<Integer> FREE_NODES = whole(BrainLayout.FREE_NODES, Group.BODY, true,
            c -> c.blueprint().freeNodes(), (d, v) -> d.blueprint.freeNodes(v), "1");

    /** Runs from before the setting existed all used the original's tournament. */
    public static final Setting<SelectionKind> SELECTION = typed(GaSettings.SELECTION, Group.SEARCH,
            SettingType.Named.one(List.of(SelectionKind.values())), false, c -> c.ga().selection(),
            (d, v) -> d.ga.selection(v), "tournament");
    /** Runs from before the setting existed all used the original's one cut. */
    public static final Setting<CrossoverKind> CROSSOVER = typed(GaSettings.CROSSOVER, Group.SEARCH,
            SettingType.Named.one(List.of(CrossoverKind.values())), false, c -> c.ga().crossover(),
            (d, v) -> d.ga.crossover(v), "one-point");
    /** Runs from before the setting existed all used the original's uniform reset. */
    public static final Setting<MutationKind> MUTATION = typed(GaSettings.MUTATION, Group.SEARCH,
            SettingType.Named.one(List.of(MutationKind.values())), false, c -> c.ga().mutation(),
            (d, v) -> d.ga.mutation(v), "uniform");
    /** Every run before the setting existed mutated uniformly, which does not read it. */
    public static final Setting<Double> MUTATION_SIGMA = decimal(GaSettings.MUTATION_SIGMA, Group.SEARCH, false,
            c -> c.ga().mutationSigma(), (d, v) -> d.ga.mutationSigma(v), GaSettings.MUTATION_SIGMA.defaultText());
    /** Runs from before the setting existed all used the original's genetic algorithm. */
    public static final Setting<Algorithm> ALGORITHM = typed(GaSettings.ALGORITHM, Group.SEARCH,
            SettingType.Named.one(List.of(Algorithm.values())), false, c -> c.ga().algorithm(),
            (d, v) -> d.ga.algorithm(v), "ga");
    /** Every run before the setting existed used the GA, which does not read it. */
    public static final Setting<Double> CMA_ES_SIGMA = decimal(GaSettings.CMA_ES_SIGMA, Group.SEARCH, false,
            c -> c.ga().cmaSigma(), (d, v) -> d.ga.cmaSigma(v), GaSettings.CMA_ES_SIGMA.defaultText());
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<List<Descriptor>> DESCRIPTORS = typed(BehaviourSearch.DESCRIPTORS, Group.SEARCH,
            SettingType.Named.listOf(Descriptor.ALL), false, c -> c.behaviour().descriptors(),
            (d, v) -> d.behaviour.descriptors(v), "airborne,turns");
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Integer> NOVELTY_K = whole(BehaviourSearch.NOVELTY_K, Group.SEARCH, false,
            c -> c.behaviour().noveltyK(), (d, v) -> d.behaviour.noveltyK(v), BehaviourSearch.NOVELTY_K.defaultText());
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Double> NOVELTY_THRESHOLD = decimal(BehaviourSearch.NOVELTY_THRESHOLD, Group.SEARCH,
            false, c -> c.behaviour().noveltyThreshold(), (d, v) -> d.behaviour.noveltyThreshold(v),
            BehaviourSearch.NOVELTY_THRESHOLD.defaultText());
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Integer> MAP_RESOLUTION = whole(BehaviourSearch.MAP_RESOLUTION, Group.SEARCH, false,
            c -> c.behaviour().mapResolution(), (d, v) -> d.behaviour.mapResolution(v),
            BehaviourSearch.MAP_RESOLUTION.defaultText());
    /** Every run before the setting existed bred by fitness, which does not read it. */
    public static final Setting<Boolean> MAP_CROSSOVER = typed(BehaviourSearch.MAP_CROSSOVER, Group.SEARCH,
            new SettingType.Flag(), false, c -> c.behaviour().mapCrossover(), (d, v) -> d.behaviour.mapCrossover(v),
            "false");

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

    private final Parameter declaration;
    private final Group group;
    private final SettingType<T> type;
    private final boolean inWindow;
    private final Function<RunConfig, T> valueIn;
    private final BiConsumer<RunConfig.Draft, T> into;
    private final String valueBeforeItExisted;

    private Setting(Parameter declaration, Group group, SettingType<T> type, boolean inWindow,
                    Function<RunConfig, T> valueIn, BiConsumer<RunConfig.Draft, T> into, String valueBeforeItExisted) {
        this.declaration = declaration;
        this.group = group;
        this.type = type;
        this.inWindow = inWindow;
        this.valueIn = valueIn;
        this.into = into;
        this.valueBeforeItExisted = valueBeforeItExisted;
        DECLARED.add(this);
    }

    /** The setting of a whole number its owner declares, in the declaration's range. */
    private static Setting<Integer> whole(Parameter declared, Group group, boolean inWindow,
                                          Function<RunConfig, Integer> valueIn,
                                          BiConsumer<RunConfig.Draft, Integer> into, String valueBeforeItExisted) {
        Parameter.Range range = declared.numbers();
        return new Setting<>(declared, group, new SettingType.Whole((long) range.min(), (long) range.max()), inWindow,
                valueIn, into, valueBeforeItExisted);
    }

    /** The setting of a decimal its owner declares, in the declaration's range. */
    private static Setting<Double> decimal(Parameter declared, Group group, boolean inWindow,
                                           Function<RunConfig, Double> valueIn,
                                           BiConsumer<RunConfig.Draft, Double> into, String valueBeforeItExisted) {
        Parameter.Range range = declared.numbers();
        return new Setting<>(declared, group, new SettingType.Decimal(range.min(), range.max()), inWindow, valueIn,
                into, valueBeforeItExisted);
    }

    /** The setting its owner declares whose values {@code type} names (kinds, a flag, a seed, a file). */
    private static <T> Setting<T> typed(Parameter declared, Group group, SettingType<T> type, boolean inWindow,
                                        Function<RunConfig, T> valueIn, BiConsumer<RunConfig.Draft, T> into,
                                        String valueBeforeItExisted) {
        return new Setting<>(declared, group, type, inWindow, valueIn, into, valueBeforeItExisted);
    }

    /** The setting of a joint drive's parameter, as the drive declares it. */
    private static Setting<Double> declaredBy(DriveParameter parameter) {
        return decimal(parameter.declaration(), Group.SIMULATION, false,
                c -> c.physics().drives().get(parameter), (d, v) -> d.physics.drive(parameter, v),
                parameter.inFirstModel() ? IN_EVERY_RUN : parameter.defaultText());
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
        return DRIVE_PARAMETERS.stream().filter(setting -> setting.key().equals(parameter.key())).findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no joint kind declares " + parameter.key()));
    }

    @Override
    public String key() {
        return declaration.key();
    }

    /** The declaration its owner makes: key, range, default, label and help. */
    public Parameter declaration() {
        return declaration;
    }

    public Group group() {
        return group;
    }

    public SettingType<T> type() {
        return type;
    }

    /** The built-in default, as a settings file writes it. */
    public String defaultText() {
        return declaration.defaultText();
    }

    /** The placeholder for the value in help, e.g. {@code N}. */
    public String paramLabel() {
        return declaration.paramLabel();
    }

    /** The window's name for it: its key in words, or with its unit. */
    public String label() {
        return declaration.label();
    }

    /** Whether the window has a field for it (the others come from the defaults or a {@code --config} file). */
    public boolean inWindow() {
        return inWindow;
    }

    /** What it means, in a sentence or two. */
    public String help() {
        return declaration.help();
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
        return type.parse(key(), value.text(), value.origin());
    }

    /** Checks {@code value} and puts it where it belongs in {@code draft}. */
    void parseInto(SettingValues.Value value, RunConfig.Draft draft) throws InvalidSettingException {
        into.accept(draft, parse(value));
    }

    @Override
    public String toString() {
        return key();
    }
}
