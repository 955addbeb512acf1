package net.geneticreanimation.run;

import java.io.IOException;
import java.util.List;
import net.geneticreanimation.creature.Worm;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.sim.ParallelEvaluator;

/**
 * One evolution run from start to end, writing its {@link RunFolder} as it goes: the single
 * driver behind both {@code evolve} and the GUI, so their folders are interchangeable.
 *
 * <p>Runs on the calling thread and evaluates on {@code threads} worker threads. Interrupt the
 * calling thread to stop: the generation in progress is abandoned and every finished one is
 * already on disk. Not thread-safe; the observer is called from the calling thread, except
 * {@link Observer#evaluated}, which comes from worker threads.
 */
public final class EvolutionRun {
    private final RunConfig config;
    private final RunFolder folder;
    private final int threads;

    public EvolutionRun(RunConfig config, RunFolder folder, int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + threads);
        }
        this.config = config;
        this.folder = folder;
        this.threads = threads;
    }

    /** Hears of a run's progress. */
    public interface Observer {
        /** Generation {@code number} starts; {@code evaluations} worms are to be simulated. */
        default void generationStarted(int number, int evaluations) {
        }

        /** {@code done} worms of the current generation are evaluated; called from worker threads. */
        default void evaluated(int done) {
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
    public Generation execute(List<Genome> start, Observer observer) throws IOException, InterruptedException {
        try (ParallelEvaluator evaluator = new ParallelEvaluator(config.physics(), config.lifespan(), threads)) {
            Evolution evolution = new Evolution(new GeneticAlgorithm(config.ga()), evaluator, config.seed());
            List<Genome> first = start != null ? start : evolution.randomPopulation(Worm.GENOME_LENGTH);
            observer.generationStarted(0, first.size());
            Generation current = evolution.first(first, progress(observer));
            finish(current, observer);
            return continueFrom(evolution, current, observer);
        }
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

    private void finish(Generation generation, Observer observer) throws IOException {
        folder.record(generation);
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
