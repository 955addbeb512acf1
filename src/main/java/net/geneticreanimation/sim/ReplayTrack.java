package net.geneticreanimation.sim;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.SensedBody;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * A whole replay, simulated once with {@link Trial} (the class evaluation uses, so the final
 * fitness is exactly the evaluated one) and kept pose by pose, so a viewer can show any step,
 * restart, or change speed without simulating again.
 *
 * <p>One thread {@link #simulate}s; any thread may read meanwhile. Steps are published a few
 * at a time through a volatile counter: a reader sees every frame below {@link #available()}
 * complete. Thread-safe in that one-writer, many-readers sense.
 */
public final class ReplayTrack {
    /**
     * Longer lives are refused: the track keeps 13 bytes per part, 8 per brain node and 8 more
     * per step (113 for the worm's five segments and five nodes).
     */
    public static final int MAX_STEPS = 2_000_000;
    /** Whether a track can hold a life of {@code lifespan} steps: the one test of {@link #MAX_STEPS}. */
    public static boolean holds(int lifespan) {
        return lifespan >= 1 && lifespan <= MAX_STEPS;
    }

    /** @throws IllegalArgumentException unless a track {@link #holds} a life of {@code lifespan} steps */
    static void requireHolds(int lifespan) {
        if (!holds(lifespan)) {
            throw new IllegalArgumentException("a replay can show 1.." + MAX_STEPS + " steps, the life span is "
                    + lifespan);
        }
    }

    /**
     * Says, for a user, that a life of {@code lifespan} steps is too long to {@code doing}
     * ("replay", "record"), for when a track does not {@link #holds hold} it.
     */
    public static String tooLong(int lifespan, String doing) {
        return "a life span of " + lifespan + " steps is too long to " + doing + "; at most " + MAX_STEPS;
    }

    /** x, y and angle. */
    private static final int VALUES_PER_PART = 3;
    /**
     * Steps are published to readers this many at a time (and the last ones at the end): the
     * publication is a volatile write, a full memory fence, and while a window keeps every life
     * of a run this runs on the evaluation threads at every step.
     */
    private static final int STEPS_PER_PUBLICATION = 16;
    private static final int STEPS_BETWEEN_INTERRUPT_CHECKS = 256;

    private final String caption;
    private final Genome genome;
    private final PhysicsSettings physics;
    private final ReplayFrame.Effectors effectors;
    private final Blueprint blueprint;
    /** The body the frames show: the genome's own when the run evolves bodies. */
    private final BodyDefinition shownBody;
    private final int parts;
    private final int lifespan;
    private final double recordedFitness;
    private final float[] poses;
    /** Per step and part, 1 if it touches the ground. */
    private final byte[] contact;
    private final double[] fitness;
    /** The task's target at each step, or null when the task has none. */
    private final double[] targets;
    /** Brain nodes, then inputs, per step. */
    private final int brainNodes;
    private final float[] brain;
    private volatile int available;
    private volatile Score finalScore;
    private double startXPx;

    /**
     * @param recordedFitness the fitness the genome was saved with, NaN if none
     * @throws IllegalArgumentException if {@code lifespan} is outside 1..{@link #MAX_STEPS}
     */
    public ReplayTrack(String caption, Genome genome, PhysicsSettings physics, Blueprint blueprint, int lifespan,
                       double recordedFitness) {
        requireHolds(lifespan);
        this.caption = caption;
        this.genome = genome;
        this.physics = physics;
        this.effectors = ReplayFrame.Effectors.of(blueprint, physics);
        this.blueprint = blueprint;
        this.shownBody = blueprint.expressedIn(genome.genes()).body();
        this.parts = blueprint.body().partCount();
        this.lifespan = lifespan;
        this.recordedFitness = recordedFitness;
        this.poses = new float[(lifespan + 1) * parts * VALUES_PER_PART];
        this.contact = new byte[(lifespan + 1) * parts];
        this.fitness = new double[lifespan + 1];
        this.targets = physics.task() == Task.FOLLOW ? new double[lifespan + 1] : null;
        this.brainNodes = blueprint.brain().nodes();
        this.brain = new float[(lifespan + 1) * 2 * brainNodes];
    }

    /** The same finished replay under another caption and recorded fitness, sharing its frames. */
    private ReplayTrack(ReplayTrack finished, String caption, double recordedFitness) {
        this.caption = caption;
        this.genome = finished.genome;
        this.physics = finished.physics;
        this.effectors = finished.effectors;
        this.blueprint = finished.blueprint;
        this.shownBody = finished.shownBody;
        this.parts = finished.parts;
        this.lifespan = finished.lifespan;
        this.recordedFitness = recordedFitness;
        this.poses = finished.poses;
        this.contact = finished.contact;
        this.fitness = finished.fitness;
        this.targets = finished.targets;
        this.brainNodes = finished.brainNodes;
        this.brain = finished.brain;
        this.startXPx = finished.startXPx;
        this.available = finished.available;
        this.finalScore = finished.finalScore;
    }

    /** The bytes a track of a {@code blueprint} animal living {@code lifespan} steps keeps. */
    public static long bytesFor(Blueprint blueprint, int lifespan) {
        long perStep = (4L * VALUES_PER_PART + 1) * blueprint.body().partCount() + 8L
                + 4L * 2 * blueprint.brain().nodes();
        return perStep * (lifespan + 1L);
    }

    /**
     * This finished replay as {@code caption}, recorded with {@code recordedFitness}: for a
     * track kept while a generation was evaluated, shown later as, say, "generation 3, best".
     *
     * @throws IllegalStateException if it is not simulated to the end yet
     */
    public ReplayTrack as(String newCaption, double newRecordedFitness) {
        if (!complete()) {
            throw new IllegalStateException("the replay is still being simulated");
        }
        return new ReplayTrack(this, newCaption, newRecordedFitness);
    }

    /**
     * Simulates the whole life, publishing each step as it is taken. Call once, from one thread.
     *
     * @throws InterruptedException if the thread is interrupted (checked every few hundred steps)
     */
    public void simulate() throws InterruptedException {
        if (available > 0) {
            throw new IllegalStateException("already simulated");
        }
        Trial trial = new Trial(genome, physics, blueprint);
        startXPx = trial.pose().x(blueprint.body().tracked());
        store(0, trial);
        int stored = 1;
        available = stored;
        while (trial.steps() < lifespan && !trial.failed()) {
            if (trial.steps() % STEPS_BETWEEN_INTERRUPT_CHECKS == 0 && Thread.currentThread().isInterrupted()) {
                throw new InterruptedException("replay abandoned");
            }
            trial.advance(1);
            if (!trial.failed()) {
                store(trial.steps(), trial);
                stored = trial.steps() + 1;
                if (stored % STEPS_PER_PUBLICATION == 0) {
                    available = stored;
                }
            }
        }
        // Every stored step before the score: a reader that sees the score sees them all.
        available = stored;
        finalScore = trial.score();
    }

    private void store(int step, Trial trial) {
        // Read live, not through a Pose copy: in the window this runs on the evaluation threads, every step.
        SensedBody body = trial.body();
        int base = step * parts * VALUES_PER_PART;
        for (int i = 0; i < parts; i++) {
            poses[base + VALUES_PER_PART * i] = (float) body.xPx(i);
            poses[base + VALUES_PER_PART * i + 1] = (float) body.yPx(i);
            poses[base + VALUES_PER_PART * i + 2] = (float) body.angle(i);
            contact[step * parts + i] = (byte) (body.touchesGround(i) ? 1 : 0);
        }
        fitness[step] = trial.score().fitness();
        if (targets != null) {
            targets[step] = trial.targetXPx();
        }
        int brainBase = step * 2 * brainNodes;
        for (int i = 0; i < brainNodes; i++) {
            brain[brainBase + i] = (float) trial.node(i);
            brain[brainBase + brainNodes + i] = (float) trial.input(i);
        }
    }

    /** How many frames (steps 0..available-1) can be read now. */
    public int available() {
        return available;
    }

    /** Whether the simulation is over; then {@link #available()} no longer grows. */
    public boolean complete() {
        return finalScore != null;
    }

    /** The last step that will ever be available: the life span, or less if the simulation broke. */
    public int lastStep() {
        Score score = finalScore;
        return score != null ? available - 1 : lifespan;
    }

    public int lifespan() {
        return lifespan;
    }

    /** The brain's weights of the genome: see {@link #brainWeights(Genome, Blueprint)}. */
    public Genome brainWeights() {
        return brainWeights(genome, blueprint);
    }

    /** The brain's weights of {@code genome} for {@code blueprint}: all of it, or its first genes when the body evolves. */
    public static Genome brainWeights(Genome genome, Blueprint blueprint) {
        return blueprint.evolvesBody() ? new Genome(blueprint.weights(genome.genes())) : genome;
    }

    public Genome genome() {
        return genome;
    }

    public String caption() {
        return caption;
    }

    public double recordedFitness() {
        return recordedFitness;
    }

    /** The final score, once {@link #complete()}. */
    public Score finalScore() {
        Score score = finalScore;
        if (score == null) {
            throw new IllegalStateException("the replay is still being simulated");
        }
        return score;
    }

    /** The frame after {@code step} steps; {@code step} must be below {@link #available()}. */
    public ReplayFrame frame(int step) {
        // The final score first: once it is set, the count read after it is final too.
        Score score = finalScore;
        int ready = available;
        if (step < 0 || step >= ready) {
            throw new IndexOutOfBoundsException("step " + step + " of " + ready + " available");
        }
        boolean finished = score != null && step == ready - 1;
        double[] x = new double[parts];
        double[] y = new double[parts];
        double[] angle = new double[parts];
        boolean[] touching = new boolean[parts];
        int base = step * parts * VALUES_PER_PART;
        for (int i = 0; i < parts; i++) {
            x[i] = poses[base + VALUES_PER_PART * i];
            y[i] = poses[base + VALUES_PER_PART * i + 1];
            angle[i] = poses[base + VALUES_PER_PART * i + 2];
            touching[i] = contact[step * parts + i] != 0;
        }
        boolean failed = finished && score.failed();
        double shownFitness = finished ? score.fitness() : fitness[step];
        double[] nodes = new double[brainNodes];
        double[] inputs = new double[brainNodes];
        int brainBase = step * 2 * brainNodes;
        for (int i = 0; i < brainNodes; i++) {
            nodes[i] = brain[brainBase + i];
            inputs[i] = brain[brainBase + brainNodes + i];
        }
        return new ReplayFrame(caption, new Pose(x, y, angle, touching), startXPx, step, lifespan, shownFitness, failed,
                finished, recordedFitness, physics.metresPerPixel(), new BrainReading(nodes, inputs), effectors,
                shownBody, targets == null ? Double.NaN : targets[step]);
    }
}
