package net.geneticreanimation.io;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.base.Refusal;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.SensorKind;
import net.geneticreanimation.creature.Sensors;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.MutationKind;
import net.geneticreanimation.sim.Arena;
import net.geneticreanimation.sim.BehaviourSearch;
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
 * @param behaviour   the descriptors and parameters of the searches that breed by behaviour
 */
public record RunConfig(int generations, long seed, int lifespan, GaSettings ga, PhysicsSettings physics,
                        Blueprint blueprint, BehaviourSearch behaviour) {
    public static final int MAX_GENERATIONS = 10_000_000;
    public static final int MAX_LIFESPAN = 10_000_000;
    public static final Parameter GENERATIONS = Parameter.whole("generations", 1, MAX_GENERATIONS, "50", "N",
            "Generations to run, counting generation 0 (the first population).");
    public static final Parameter SEED = Parameter.typed("seed", "1", "SEED",
            "Seed of the run's single random source: the same seed gives the same run, bit for bit.");
    public static final Parameter LIFESPAN = Parameter.whole("lifespan", 1, MAX_LIFESPAN, "4000", "STEPS",
            "Physics steps per creature (4000 steps = 66.7 s of simulated time at 1/60 s).")
            .labelled("life span (steps)");

    /** Checks every component and every rule between them, however the config is made. */
    public RunConfig {
        Objects.requireNonNull(ga, "ga");
        Objects.requireNonNull(physics, "physics");
        Objects.requireNonNull(blueprint, "blueprint");
        Objects.requireNonNull(behaviour, "behaviour");
        GENERATIONS.check(generations);
        LIFESPAN.check(lifespan);
        Arena.requireSameJoint(blueprint, physics);
        Refusal.check(problem(ga, physics, blueprint, behaviour));
    }

    /**
     * The rules between the records of a config, kept here once and run for every config (by
     * {@link #from} first, to name the settings to blame): the task must be able to run on the
     * ground, the original's joint must be gentle enough for the lightest parts it drives, and the
     * behaviour search must fit the algorithm and the body ({@link BehaviourSearch#problem}). The
     * first broken, or none. (Rules within the GA settings or the physics are theirs:
     * {@link GaSettings#problem}, {@link PhysicsSettings#problem}.)
     */
    public static Optional<Refusal> problem(GaSettings ga, PhysicsSettings physics, Blueprint blueprint,
                                            BehaviourSearch behaviour) {
        Optional<String> task = physics.task().problem(physics);
        if (task.isPresent()) {
            return Optional.of(Refusal.of(task.get(), Setting.TERRAIN));
        }
        if (physics.followVaries() != net.geneticreanimation.sim.Habitat.Varies.NEVER
                && physics.task() != net.geneticreanimation.sim.Task.FOLLOW) {
            return Optional.of(Refusal.of("follow-varies=" + physics.followVaries().key() + " draws the follow task's"
                    + " targets anew, but the task is " + physics.task().key() + " (give task=follow)",
                    Setting.FOLLOW_VARIES, Setting.TASK));
        }
        Optional<Refusal> light = originalJointOnLightParts(blueprint, physics);
        return light.isPresent() ? light : behaviour.problem(ga.algorithm(), blueprint.body());
    }

    /** A config with the default {@link BehaviourSearch}. */
    public RunConfig(int generations, long seed, int lifespan, GaSettings ga, PhysicsSettings physics,
                     Blueprint blueprint) {
        this(generations, seed, lifespan, ga, physics, blueprint, BehaviourSearch.DEFAULT);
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
        Draft draft = new Draft();
        for (Setting<?> setting : Setting.values()) {
            setting.parseInto(values.get(setting), draft);
        }
        refuse(values, draft.ga.problem());
        String sigmaProblem = MutationKind.sigmaProblem(Setting.MUTATION_SIGMA.parse(values.get(Setting.MUTATION_SIGMA)));
        if (sigmaProblem != null) {
            throw new InvalidSettingException(values.get(Setting.MUTATION_SIGMA).origin(),
                    Setting.MUTATION_SIGMA.key() + " " + sigmaProblem);
        }
        String cmaSigmaProblem = GaSettings.cmaSigmaProblem(Setting.CMA_ES_SIGMA.parse(values.get(Setting.CMA_ES_SIGMA)));
        if (cmaSigmaProblem != null) {
            throw new InvalidSettingException(values.get(Setting.CMA_ES_SIGMA).origin(),
                    Setting.CMA_ES_SIGMA.key() + " " + cmaSigmaProblem);
        }
        refuse(values, draft.physics.problem());
        GaSettings ga = draft.ga.build();
        PhysicsSettings physics = taskChecked(draft.physics.build(), values);
        Blueprint blueprint = draft.blueprint.body(body(draft, values))
                .sensors(new Sensors(draft.inputs, draft.sinePeriod)).joint(physics.joint()).build();
        BehaviourSearch behaviour = draft.behaviour.build();
        refuse(values, problem(ga, physics, blueprint, behaviour));
        return new RunConfig(draft.generations, draft.seed, draft.lifespan, ga, physics, blueprint, behaviour);
    }

    /**
     * The settings with the task's {@linkplain net.geneticreanimation.sim.Task#defaultTerrain default ground}
     * when the terrain is the built-in default (climb: steps-up), refused in one line when the task cannot be run on them (climb on flat ground given).
     */
    private static PhysicsSettings taskChecked(PhysicsSettings physics, SettingValues values)
            throws InvalidSettingException {
        net.geneticreanimation.sim.Task task = physics.task();
        if (task.defaultTerrain().isPresent() && physics.habitat().terrain().isFlat()
                && values.get(Setting.TERRAIN).origin().startsWith(SettingsFile.DEFAULTS_FILE.toString())) {
            physics = physics.toBuilder().terrain(TerrainFile.shipped(task.defaultTerrain().get())).build();
        }
        java.util.Optional<String> problem = task.problem(physics);
        if (problem.isPresent()) {
            throw new InvalidSettingException(values.get(Setting.TERRAIN).origin(), problem.get());
        }
        return physics;
    }

    /**
     * The original's joint kicks the parts it joins with a spring impulse of a fixed size, sized
     * for the worm's segments: a part lighter than a segment turns and flies that much faster,
     * as if the joint were stronger. The stability sweep flung light legs past the sane speed at
     * the worm's strongest joint (docs/reliability.md). So for the original's joint the strength
     * is held to {@link PhysicsSettings#maxOriginalJointStrength} of the lighter part of each
     * joint it drives.
     */
    private static Optional<Refusal> originalJointOnLightParts(Blueprint blueprint, PhysicsSettings physics) {
        BodyDefinition body = blueprint.body();
        double strength = physics.effectiveJointStrength();
        for (int j = 0; j < body.jointCount(); j++) {
            if (blueprint.driveOf(j) != JointKind.ORIGINAL) {
                continue;
            }
            BodyDefinition.Joint joint = body.joint(j);
            BodyDefinition.Part light = body.part(joint.partA()).mass() <= body.part(joint.partB()).mass()
                    ? body.part(joint.partA()) : body.part(joint.partB());
            double allowed = PhysicsSettings.maxOriginalJointStrength(light.mass());
            if (allowed < PhysicsSettings.MIN_JOINT_STRENGTH) {
                return Optional.of(Refusal.of(String.format(Locale.ROOT, "the original's joint cannot"
                        + " drive body %s: its part %s weighs %.3g of a worm segment, so no %s (at least %s) is"
                        + " gentle enough for it (docs/reliability.md); choose another %s (servo, revolute-spring,"
                        + " muscle) or make the part larger or denser", body.name(), light.name(), light.mass(),
                        Setting.JOINT_STRENGTH.key(), PhysicsSettings.MIN_JOINT_STRENGTH, Setting.JOINT.key()),
                        Setting.JOINT_STRENGTH, Setting.BODY, Setting.JOINT, Setting.GRAVITY,
                        Setting.STRENGTH_SCALES_WITH_GRAVITY));
            }
            if (strength > allowed) {
                return Optional.of(Refusal.of(String.format(Locale.ROOT, "%s must be at most %.3g with"
                        + " the original's joint on body %s, was %s: its part %s weighs %.3g of a worm segment, and"
                        + " the joint's spring kicks a light part that much harder (docs/reliability.md)",
                        Setting.JOINT_STRENGTH.key(), allowed, body.name(), strength,
                        light.name(), light.mass()), Setting.JOINT_STRENGTH, Setting.BODY, Setting.JOINT, Setting.GRAVITY,
                        Setting.STRENGTH_SCALES_WITH_GRAVITY));
            }
        }
        return Optional.empty();
    }

    /** The most cells a MAP-Elites grid may have: {@link BehaviourSearch#MAX_MAP_CELLS}. */
    public static final int MAX_MAP_CELLS = BehaviourSearch.MAX_MAP_CELLS;

    /**
     * A run config being built from checked values: each {@link Setting} puts its value in its
     * place. Not thread-safe: it lives inside one call of {@link #from}.
     */
    static final class Draft {
        int generations;
        long seed;
        int lifespan;
        final GaSettings.Builder ga = GaSettings.builder();
        final BehaviourSearch.Builder behaviour = BehaviourSearch.builder();
        final PhysicsSettings.Builder physics = PhysicsSettings.builder();
        BodyDefinition body;
        int segments;
        List<SensorKind> inputs;
        int sinePeriod;
        final Blueprint.Builder blueprint = Blueprint.builder();
    }

    /**
     * The body: the worm of {@code segments} segments, or the body named; {@code segments} other
     * than the original's 5 belongs to the worm alone. The worm is {@code body=worm} by name: a body
     * file (say {@code worm.body}) or one written inline is that body as it is, whatever it is called.
     */
    private static BodyDefinition body(Draft draft, SettingValues values) throws InvalidSettingException {
        if (values.get(Setting.BODY).text().strip().equals("worm")) {
            return BodyDefinition.chain(draft.segments);
        }
        if (draft.segments != BodyDefinition.WORM.partCount()) {
            throw new InvalidSettingException(values.get(Setting.SEGMENTS).origin(), Setting.SEGMENTS.key()
                    + " applies to body=worm only; body " + (draft.body.name().equals("worm")
                    ? values.get(Setting.BODY).text() : draft.body.name()) + " has its own parts");
        }
        return draft.body;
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
        String joint = blueprint.hasMuscles() ? Setting.JOINT.key() + "=" + Setting.JOINT.textIn(this) + ", " : "";
        String body = blueprint.body().isWorm() ? Setting.SEGMENTS.key() + "=" + Setting.SEGMENTS.textIn(this)
                : Setting.BODY.key() + "=" + blueprint.body().name();
        return joint + body + ", "
                + Setting.INPUTS.key() + "=" + Setting.INPUTS.textIn(this) + ", "
                + Setting.FREE_NODES.key() + "=" + Setting.FREE_NODES.textIn(this) + ": "
                + blueprint.brain().nodes() + " nodes"
                + (blueprint.evolvesBody() ? ", " + Setting.EVOLVE_BODY.key() + "=true: " + blueprint.bodyGenes()
                + " body genes" : "");
    }

    /**
     * Whether each generation lives in a world of its own: its drawing of the terrain ({@code
     * terrain-varies=generation}) or its follow targets ({@code follow-varies=generation}).
     */
    public boolean variesByGeneration() {
        return physics.variesByGeneration();
    }

    /**
     * The settings generation {@code generation}'s genomes were evaluated with: these, or with a
     * varying terrain (or follow targets) its drawing for that generation, written out so that it no longer varies.
     */
    public RunConfig inGeneration(int generation) {
        return variesByGeneration() ? new RunConfig(generations, seed, lifespan, ga,
                physics.inGeneration(seed, generation), blueprint, behaviour) : this;
    }

    /** This config with another population size (and the elite cut to fit it). */
    public RunConfig withPopulation(int size) {
        return new RunConfig(generations, seed, lifespan, ga.withPopulation(size), physics, blueprint, behaviour);
    }

    /** Refuses what {@code refusal} says, if anything, blaming the first involved setting the user gave. */
    private static void refuse(SettingValues values, Optional<Refusal> refusal) throws InvalidSettingException {
        if (refusal.isPresent()) {
            Setting<?>[] involved = refusal.get().involved().stream()
                    .map(key -> Setting.ofKey(key).orElseThrow()).toArray(Setting<?>[]::new);
            throw new InvalidSettingException(blamed(values, involved), refusal.get().reason());
        }
    }

    /**
     * Where a refusal that depends on several settings points: the first of {@code involved}
     * that the user set (an option, a settings file), never the built-in defaults' file when
     * any was set, since the user never named that file; the first's own origin otherwise.
     */
    private static String blamed(SettingValues values, Setting<?>... involved) {
        String builtIn = SettingsFile.DEFAULTS_FILE + ":";
        for (Setting<?> setting : involved) {
            String origin = values.get(setting).origin();
            if (!origin.startsWith(builtIn)) {
                return origin;
            }
        }
        return values.get(involved[0]).origin();
    }

    /**
     * Refuses a model version this program does not simulate, naming it: a file of a newer
     * program's model must not be replayed differently.
     */
    static void checkModel(SettingValues.Value model) throws InvalidSettingException {
        if (Keyed.byKey(ModelVersion.class, model.text()).isPresent()) {
            return;
        }
        String known = Keyed.keys(List.of(ModelVersion.values()));
        if (model.origin().startsWith("--")) {
            throw new InvalidSettingException(model.origin(), "must be one of the model versions this program simulates, "
                    + known + "; was '" + Numbers.excerpt(model.text()) + "'");
        }
        throw new InvalidSettingException(model.origin(), "written for model version '"
                + Numbers.excerpt(model.text()) + "', but this program simulates model versions " + known
                + " only; replay or resume it with the program version that wrote it");
    }

    /** Every setting as the text a settings file holds; doubles as Java prints them, so they read back exactly. */
    public Map<Setting<?>, String> toValues() {
        Map<Setting<?>, String> values = new LinkedHashMap<>();
        for (Setting<?> setting : Setting.values()) {
            values.put(setting, setting.textIn(this));
        }
        return values;
    }

    /** This config as raw values from {@code origin}, e.g. to layer command-line options over it. */
    public SettingValues toSettingValues(String origin) {
        SettingValues values = SettingValues.empty();
        for (Map.Entry<Setting<?>, String> e : toValues().entrySet()) {
            values = values.with(e.getKey(), e.getValue(), origin);
        }
        return values;
    }
}
