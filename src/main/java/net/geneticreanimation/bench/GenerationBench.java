package net.geneticreanimation.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.stream.Stream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;

/**
 * Times whole generations end to end as {@code evolve} runs them, through the same
 * {@link EvolutionRun}: breeding, evaluating the newcomers on all threads, and writing the
 * generation's files to a run folder (a temporary one, deleted afterwards). Generation 0 and
 * the warm-up generations are not measured.
 *
 * <p>Not thread-safe: one thread runs it.
 */
public final class GenerationBench {
    private final BenchSettings settings;

    public GenerationBench(BenchSettings settings) {
        this.settings = settings;
    }

    /**
     * Time per generation, ms, and how many animals each generation evaluated.
     *
     * @param milliseconds       whole generations: breeding, evaluating and writing the files
     * @param recordMilliseconds from the last evaluation's end to the generation's files being
     *                           written (each is synced to disk)
     */
    public record Figures(int population, int lifespan, int threads, int evaluationsPerGeneration,
                          Spread milliseconds, Spread recordMilliseconds) {
        /** Milliseconds per evaluated animal, the figure that stays flat when cost grows linearly. */
        public Spread millisecondsPerEvaluation() {
            return milliseconds.dividedBy(evaluationsPerGeneration);
        }
    }

    /**
     * Times {@code repetitions} generations of {@code population} animals living {@code lifespan}
     * steps, evaluated on {@code threads} threads.
     */
    public Figures run(int population, int lifespan, int repetitions, int threads)
            throws IOException, InterruptedException, InputFileException {
        GaSettings base = settings.ga();
        GaSettings ga = base.withPopulation(population);
        int first = 1 + settings.warmups();
        RunConfig config = new RunConfig(first + repetitions, settings.seed(), lifespan, ga, settings.physics(),
                settings.blueprint());
        Path directory = Files.createTempDirectory("bench-run");
        try {
            Timings timings = new Timings(config.generations());
            new EvolutionRun(RunStart.fresh(config, RunFolder.create(directory, config, "bench")), threads)
                    .evolve(timings);
            double[] ms = new double[repetitions];
            double[] recordMs = new double[repetitions];
            for (int r = 0; r < repetitions; r++) {
                int g = first + r;
                ms[r] = (timings.done.get(g) - timings.started.get(g)) / 1e6;
                recordMs[r] = (timings.done.get(g) - timings.evaluated.get(g)) / 1e6;
            }
            return new Figures(population, lifespan, threads, population - ga.eliteCount(), Spread.of(ms),
                    Spread.of(recordMs));
        } finally {
            deleteTree(directory);
        }
    }

    /** When each generation started, finished its last evaluation, and was written. */
    private static final class Timings implements EvolutionRun.Observer {
        final AtomicLongArray started;
        final AtomicLongArray evaluated;
        final AtomicLongArray done;
        private volatile int current;
        private volatile int evaluations;

        Timings(int generations) {
            started = new AtomicLongArray(generations);
            evaluated = new AtomicLongArray(generations);
            done = new AtomicLongArray(generations);
        }

        @Override
        public void generationStarted(int number, int evaluationCount) {
            current = number;
            evaluations = evaluationCount;
            started.set(number, System.nanoTime());
        }

        @Override
        public void evaluated(int finished) {
            if (finished == evaluations) {
                evaluated.set(current, System.nanoTime());
            }
        }

        @Override
        public void generationDone(Generation generation) {
            done.set(generation.number(), System.nanoTime());
        }
    }

    private static void deleteTree(Path directory) throws IOException {
        try (Stream<Path> paths = Files.walk(directory)) {
            for (Path path : paths.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(path);
            }
        }
    }
}
