package net.geneticreanimation.run;

import java.io.IOException;
import java.nio.channels.ClosedByInterruptException;
import java.nio.file.Files;
import java.util.List;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.sim.Life;
import net.geneticreanimation.sim.ParallelEvaluator;

/**
 * One evolution run from start to end, writing its {@link RunFolder} as it goes: the single
 * driver behind both {@code evolve} and the GUI, so their folders are interchangeable.
 *
 * <p>Runs on the calling thread and evaluates on {@code threads} worker threads. Interrupt the
 * calling thread to stop: the generation in progress is abandoned and every finished one is
 * already on disk; {@link #resume} continues it later, with the same result as if it had never
 * stopped. While it runs, it holds a {@link RunClaim} on the folder, so no other run writes
 * it at the same time. Not thread-safe; the observer is called from the calling thread, except
 * {@link Observer#evaluated}, which comes from worker threads.
 */
public final class EvolutionRun {
    private final RunConfig config;
    private final RunFolder folder;
    private final int threads;
    private final Life life;

    public EvolutionRun(RunConfig config, RunFolder folder, int threads) {
        this(config, folder, threads, Life.of(config.physics(), config.blueprint(), config.lifespan()));
    }

    /**
     * A run whose worms are simulated by {@code life}, which must be {@code config}'s life (it
     * may keep what it sees, as the window does to show the newest generation).
     */
    public EvolutionRun(RunConfig config, RunFolder folder, int threads, Life life) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + threads);
        }
        this.config = config;
        this.folder = folder;
        this.threads = threads;
        this.life = life;
    }

    /** Hears of a run's progress. */
    public interface Observer {
        /** Generation {@code number} starts; {@code evaluations} worms are to be simulated. */
        default void generationStarted(int number, int evaluations) {
        }

        /** {@code done} worms of the current generation are evaluated; called from worker threads. */
        default void evaluated(int done) {
        }

        /**
         * Generation {@code generation} is evaluated and its files are written next: a file this
         * adds to the folder (a GIF of the best) is on disk before {@code stats.csv} marks the
         * generation complete, so a stop at any moment leaves every complete generation with it.
         * Called on the calling thread; throwing stops the run before the generation is recorded.
         */
        default void generationEvaluated(Generation generation) throws IOException, InterruptedException {
        }

        /** Generation {@code generation} is evaluated and written to the folder. */
        default void generationDone(Generation generation) {
        }
    }

    /**
     * Evaluates {@code start} (or, if null, a random population from the seed) as generation 0
     * and evolves until the configured number of generations is done.
     *
     * @return the last generation
     */
    @SuppressWarnings("try") // the claim is held for its scope, never named in it
    public Generation execute(List<Genome> start, Observer observer) throws IOException, InterruptedException {
        try (RunClaim claim = folder.claim();
             ParallelEvaluator evaluator = new ParallelEvaluator(life, threads)) {
            if (Files.exists(folder.directory().resolve(RunFolder.STATS))) {
                // A folder not claimed since its creation, resumed by another process meanwhile:
                // starting again would undo that process's work.
                throw new RunClaim.Busy(folder.directory() + ": another process has written this run since it was"
                        + " created; continue it with --resume");
            }
            Evolution evolution = evolution(evaluator);
            return continueFrom(evolution, evaluateFirst(evolution, start, observer), observer);
        }
    }

    /**
     * Continues the run saved in {@code point}, which must be this run's folder and settings
     * (see {@link #resuming}): first removes what a cut-short generation left, then evolves from
     * the last complete generation (or evaluates generation 0 again if none is complete) until
     * the configured number of generations is done. The folder ends up byte for byte as if the
     * run had never stopped.
     *
     * @return the last generation
     */
    @SuppressWarnings("try") // the claim is held for its scope, never named in it
    public Generation resume(ResumePoint point, Observer observer) throws IOException, InterruptedException {
        if (point.folder() != folder || !point.config().equals(config)) {
            throw new IllegalArgumentException("the resume point belongs to another run; use EvolutionRun.resuming");
        }
        // The folder read may since have been swapped for another: checked before the claim
        // (which would add a lock file to the other folder) and again under it.
        folder.checkUnchanged();
        try (RunClaim claim = RunClaim.take(folder)) {
            folder.checkUnchanged();
            point.discardUnfinished();
            if (point.lastComplete().isPresent() && point.finished()) {
                return point.lastComplete().get();
            }
            try (ParallelEvaluator evaluator = new ParallelEvaluator(life, threads)) {
                Evolution evolution = evolution(evaluator);
                Generation current = point.lastComplete().isPresent()
                        ? point.lastComplete().get()
                        : evaluateFirst(evolution, point.startPopulation().orElse(null), observer);
                return continueFrom(evolution, current, observer);
            }
        }
    }

    /** The run that continues {@code point}: call {@link #resume} with the same point. */
    public static EvolutionRun resuming(ResumePoint point, int threads) {
        return new EvolutionRun(point.config(), point.folder(), threads);
    }

    /** The run that continues {@code point} with its worms simulated by {@code life} (see the constructor). */
    public static EvolutionRun resuming(ResumePoint point, int threads, Life life) {
        return new EvolutionRun(point.config(), point.folder(), threads, life);
    }

    private Evolution evolution(ParallelEvaluator evaluator) {
        return new Evolution(new GeneticAlgorithm(config.ga()), evaluator, config.seed());
    }

    private Generation evaluateFirst(Evolution evolution, List<Genome> start, Observer observer)
            throws IOException, InterruptedException {
        List<Genome> first = start != null ? start : evolution.randomPopulation(config.genomeLength());
        observer.generationStarted(0, first.size());
        Generation generation = evolution.first(first, progress(observer));
        finish(generation, observer);
        return generation;
    }

    private Generation continueFrom(Evolution evolution, Generation current, Observer observer)
            throws IOException, InterruptedException {
        int evaluationsPerGeneration = config.ga().populationSize() - Math.min(config.ga().eliteCount(),
                config.ga().populationSize());
        while (current.number() < config.generations() - 1) {
            if (Thread.currentThread().isInterrupted()) {
                throw new InterruptedException("stopped after generation " + current.number());
            }
            observer.generationStarted(current.number() + 1, evaluationsPerGeneration);
            current = evolution.next(current, progress(observer));
            finish(current, observer);
        }
        return current;
    }

    private void finish(Generation generation, Observer observer) throws IOException, InterruptedException {
        try {
            folder.checkUnchanged();
            observer.generationEvaluated(generation);
            folder.record(generation);
        } catch (ClosedByInterruptException e) {
            // Stopped while writing: the file being written keeps its old content (or stays absent).
            throw new InterruptedException("stopped while writing generation " + generation.number());
        }
        observer.generationDone(generation);
    }

    private static Evaluator.Progress progress(Observer observer) {
        return observer::evaluated;
    }

    public RunConfig config() {
        return config;
    }

    public RunFolder folder() {
        return folder;
    }
}
