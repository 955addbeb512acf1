package net.geneticreanimation.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;
import net.geneticreanimation.creature.Worm;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.sim.ParallelEvaluator;

/**
 * Times whole generations end to end as {@code evolve} runs them: breeding, evaluating the
 * newcomers on all threads, and writing the generation's files to a run folder (a temporary
 * one, deleted afterwards). Each measured generation follows the one before, as in a run.
 *
 * <p>Not thread-safe: one thread runs it.
 */
public final class GenerationBench {
    private final BenchSettings settings;

    public GenerationBench(BenchSettings settings) {
        this.settings = settings;
    }

    /**
     * Time per generation, ms, and how many worms each generation evaluated.
     *
     * @param milliseconds       whole generations: breeding, evaluating and writing the files
     * @param recordMilliseconds writing the generation's files alone (each is synced to disk)
     */
    public record Figures(int population, int lifespan, int evaluationsPerGeneration, Spread milliseconds,
                          Spread recordMilliseconds) {
        /** Milliseconds per evaluated worm, the figure that stays flat when cost grows linearly. */
        public Spread millisecondsPerEvaluation() {
            return milliseconds.dividedBy(evaluationsPerGeneration);
        }
    }

    /** Times {@code repetitions} generations of {@code population} worms living {@code lifespan} steps. */
    public Figures run(int population, int lifespan, int repetitions) throws IOException, InterruptedException {
        GaSettings base = settings.ga();
        GaSettings ga = new GaSettings(population, base.crossoverRate(), base.mutationRate(),
                base.tournamentSize(), Math.min(base.eliteCount(), population));
        RunConfig config = new RunConfig(1 + settings.warmups() + repetitions, settings.genomeSeed(), lifespan, ga,
                settings.physics());
        Path directory = Files.createTempDirectory("bench-run");
        try (ParallelEvaluator evaluator = new ParallelEvaluator(settings.physics(), lifespan, settings.threads())) {
            RunFolder folder = RunFolder.create(directory, config, "bench");
            Evolution evolution = new Evolution(new GeneticAlgorithm(ga), evaluator, config.seed());
            Generation current = evolution.first(evolution.randomPopulation(Worm.GENOME_LENGTH),
                    Evaluator.Progress.NONE);
            folder.record(current);
            for (int w = 0; w < settings.warmups(); w++) {
                current = evolution.next(current, Evaluator.Progress.NONE);
                folder.record(current);
            }
            double[] ms = new double[repetitions];
            double[] recordMs = new double[repetitions];
            for (int r = 0; r < repetitions; r++) {
                long start = System.nanoTime();
                current = evolution.next(current, Evaluator.Progress.NONE);
                long evaluated = System.nanoTime();
                folder.record(current);
                long end = System.nanoTime();
                ms[r] = (end - start) / 1e6;
                recordMs[r] = (end - evaluated) / 1e6;
            }
            return new Figures(population, lifespan, population - ga.eliteCount(), Spread.of(ms), Spread.of(recordMs));
        } finally {
            deleteTree(directory);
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
