package net.geneticreanimation.sim;

import net.geneticreanimation.brain.Brain;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.Creature;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.SensedBody;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * One creature's life in a fresh {@link Arena}: each step advances the physics once and then
 * lets the creature act once, as the original did. After every step the simulation is checked;
 * a broken one stops at once and scores {@link Score#failure()}. Evaluation and replay both
 * use this class, so a replay is the evaluation, step for step.
 *
 * <p>Fitness is the settings' {@link Task}'s: by default the x displacement of the tracked part (the worm's front segment), in
 * original pixels (positive is rightwards, away from the wall). Not thread-safe.
 */
public final class Trial {
    /**
     * A body farther than this from the origin at the start, in original pixels, counts as
     * broken; the bound then grows with the time simulated (see {@link #boundPx}).
     */
    public static final double SANE_BOUND_PX = 1.0e5;
    /**
     * A body faster than this, in original pixels per second, counts as broken. Evolved animals
     * move at a few hundred px/s; jbox2d caps a body at 2 m per step (6000 px/s at the default
     * scale and step), and a solver that has blown up pins bodies at that cap.
     */
    public static final double SANE_SPEED_PX_PER_S = 5.0e3;

    private final Arena arena;
    private final Blueprint blueprint;
    private final Creature creature;
    private final Brain brain;
    private final Task.Tally tally;
    private final PhysicsSettings settings;
    private int steps;
    private boolean failed;

    /** A fresh arena with a creature of {@code blueprint} whose brain has {@code genome}'s weights. */
    public Trial(Genome genome, PhysicsSettings settings, Blueprint blueprint) {
        this(genome, new Arena(settings), blueprint);
    }

    /**
     * A creature of {@code blueprint} in {@code arena}, which must be fresh (nothing stepped or
     * built in it): for a benchmark that measures an arena changed from the settings.
     */
    public Trial(Genome genome, Arena arena, Blueprint blueprint) {
        if (genome.length() != blueprint.genomeLength()) {
            throw new IllegalArgumentException("the creature needs " + blueprint.genomeLength()
                    + " genes, the genome has " + genome.length());
        }
        this.arena = arena;
        double[] genes = genome.genes();
        this.blueprint = blueprint.expressedIn(genes);
        this.creature = arena.addAnimal(this.blueprint);
        this.brain = new Brain(blueprint.brain(), blueprint.weights(genes));
        this.settings = arena.settings();
        this.tally = settings.task().start(creature, settings);
        creature.aimAt(tally.targetXPx());
    }

    /**
     * How far from the origin a sound body can be after {@code steps} steps, in original pixels:
     * {@link #SANE_BOUND_PX} plus twice the way the speed bound allows in that time (twice, for
     * what the position solver moves without velocity). A body slower than the speed bound at
     * every step cannot get farther, so only a broken simulation (one that moves bodies without
     * velocity) crosses it; a fixed bound would instead fail sound animals of long lives or no
     * gravity, which travel steadily. Up to 10⁵ px it is the fixed bound of before, which no
     * sound animal of the tested ranges reached.
     */
    public static double boundPx(PhysicsSettings settings, int steps) {
        return SANE_BOUND_PX + 2 * SANE_SPEED_PX_PER_S * settings.timeStep() * steps;
    }

    /**
     * The largest fitness magnitude a sound life of {@code lifespan} steps can score: the tracked
     * part starts near the origin and stays within {@link #boundPx}. A recorded fitness
     * beyond it (other than the failure score) came from no simulation.
     */
    public static double maxFitnessPx(PhysicsSettings settings, int lifespan) {
        return 2 * boundPx(settings, lifespan);
    }

    /** Runs a whole life span and scores it. */
    public static Score evaluate(Genome genome, PhysicsSettings settings, Blueprint blueprint, int lifespan) {
        Trial trial = new Trial(genome, settings, blueprint);
        trial.advance(lifespan);
        return trial.score();
    }

    /**
     * Advances up to {@code count} steps, stopping early if the simulation breaks.
     *
     * @return the number of steps actually taken
     */
    public int advance(int count) {
        int taken = 0;
        while (taken < count && !failed) {
            arena.step();
            steps++;
            taken++;
            if (!creature.isSound(boundPx(settings, steps), SANE_SPEED_PX_PER_S)) {
                failed = true;
                break;
            }
            tally.step(creature);
            creature.aimAt(tally.targetXPx());
            creature.act(brain);
        }
        return taken;
    }

    /** The score so far: the task's fitness (the original's: the tracked part's displacement), or the failure score. */
    public Score score() {
        return failed ? Score.failure() : Score.of(tally.fitness(creature, creature.workPx()));
    }

    /** The mechanical work the drives have done so far, kg·px²/s²: see {@link Creature#workPx}. */
    public double workPx() {
        return creature.workPx();
    }

    /** The task's target now, px along x, or NaN if the task has none. */
    public double targetXPx() {
        return tally.targetXPx();
    }

    public int steps() {
        return steps;
    }

    public boolean failed() {
        return failed;
    }

    public Pose pose() {
        return creature.pose();
    }

    /** The creature as it is now, read live (no copy, unlike {@link #pose}); changes as the trial advances. */
    public SensedBody body() {
        return creature;
    }

    /** What the creature was built from: its own body, when the run evolves bodies. */
    public Blueprint blueprint() {
        return blueprint;
    }

    /** How many nodes the brain has. */
    public int brainNodes() {
        return brain.nodes();
    }

    /** Brain node {@code i}'s value now, in [-1, 1]; for a viewer that shows the brain at work. */
    public double node(int i) {
        return brain.node(i);
    }

    /** Brain input {@code i} as the nodes received it in the latest step, squashed into [-1, 1]. */
    public double input(int i) {
        return brain.input(i);
    }

}
