package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntFunction;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;

/**
 * Evaluates genomes on a fixed pool of threads, one fresh world per evaluation. Each result is
 * written by index, and a world never shares mutable state with another, so the scores are
 * the same bits for any number of threads; one {@linkplain #describing describing} its lives gives
 * each genome's behaviour descriptors with its score, as deterministically. Thread-safe; close it to stop its threads.
 */
public final class ParallelEvaluator implements Evaluator, AutoCloseable {
    /** The most threads a user may ask for: far more than any machine here has cores. */
    public static final int MAX_THREADS = 1024;

    private final IntFunction<Life> lifeIn;
    /** The described life of each generation, or null: then each genome is given {@link #lifeIn}'s score only. */
    private final IntFunction<DescribedLife> describedIn;
    private final boolean varies;
    private final int threads;
    private final ExecutorService pool;

    public ParallelEvaluator(PhysicsSettings settings, Blueprint blueprint, int lifespan, int threads) {
        this(Life.of(settings, blueprint, lifespan), threads);
    }

    /** Evaluates each genome with {@code life}, which must be thread-safe. */
    public ParallelEvaluator(Life life, int threads) {
        this(generation -> life, false, threads);
    }

    /**
     * Evaluates each genome of generation g with {@code lifeIn.apply(g)}, which must be
     * thread-safe; {@code varies} says whether the world changes with the generation.
     */
    public ParallelEvaluator(IntFunction<Life> lifeIn, boolean varies, int threads) {
        this(lifeIn, null, varies, threads);
    }

    /**
     * Evaluates and describes each genome of generation g with {@code describedIn.apply(g)}
     * ({@link #evaluateIndividuals}: each with its score and behaviour); {@code varies} says
     * whether the world changes with the generation.
     */
    public static ParallelEvaluator describing(IntFunction<DescribedLife> describedIn, boolean varies, int threads) {
        return new ParallelEvaluator(null, describedIn, varies, threads);
    }

    private ParallelEvaluator(IntFunction<Life> lifeIn, IntFunction<DescribedLife> describedIn, boolean varies,
                              int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + threads);
        }
        this.lifeIn = lifeIn;
        this.describedIn = describedIn;
        this.varies = varies;
        this.threads = threads;
        this.pool = Executors.newFixedThreadPool(threads, daemonThreads());
    }

    private static ThreadFactory daemonThreads() {
        AtomicInteger count = new AtomicInteger();
        return task -> {
            Thread thread = new Thread(task, "evaluator-" + count.incrementAndGet());
            thread.setDaemon(true);
            return thread;
        };
    }

    public int threads() {
        return threads;
    }

    @Override
    public List<Score> evaluate(List<Genome> genomes, Progress progress) throws InterruptedException {
        return evaluate(0, genomes, progress);
    }

    @Override
    public boolean variesByGeneration() {
        return varies;
    }

    @Override
    public List<Score> evaluate(int generation, List<Genome> genomes, Progress progress) throws InterruptedException {
        return evaluateIndividuals(generation, genomes, progress).stream().map(Individual::score).toList();
    }

    @Override
    public List<Individual> evaluateIndividuals(List<Genome> genomes, Progress progress) throws InterruptedException {
        return evaluateIndividuals(0, genomes, progress);
    }

    /** Each genome with its score and, for an evaluator {@linkplain #describing describing} them, its behaviour. */
    @Override
    public List<Individual> evaluateIndividuals(int generation, List<Genome> genomes, Progress progress)
            throws InterruptedException {
        Life life = lifeIn == null ? null : lifeIn.apply(generation);
        DescribedLife described = describedIn == null ? null : describedIn.apply(generation);
        AtomicInteger done = new AtomicInteger();
        List<Future<Individual>> futures = new ArrayList<>(genomes.size());
        for (Genome genome : genomes) {
            futures.add(pool.submit(() -> {
                Individual individual = life != null ? new Individual(genome, life.live(genome))
                        : described.live(genome);
                progress.finished(done.incrementAndGet());
                return individual;
            }));
        }
        List<Individual> individuals = new ArrayList<>(genomes.size());
        try {
            for (Future<Individual> future : futures) {
                individuals.add(future.get());
            }
        } catch (InterruptedException e) {
            futures.forEach(f -> f.cancel(true));
            throw e;
        } catch (ExecutionException e) {
            futures.forEach(f -> f.cancel(true));
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException("evaluation failed", cause);
        }
        return individuals;
    }

    @Override
    public void close() {
        pool.shutdownNow();
    }
}
