package net.geneticreanimation.bench;

import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.TreeMap;
import net.geneticreanimation.evolution.Breeder;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Offspring;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.search.Archives;
import net.geneticreanimation.search.Breeders;
import net.geneticreanimation.sim.DescribedLife;
import net.geneticreanimation.search.CmaEsBreeder;
import net.geneticreanimation.search.CmaState;
import net.geneticreanimation.sim.ParallelEvaluator;

/**
 * The search's own cost against the simulation's, measured in one run of a config's algorithm:
 * the time spent breeding each generation (selection and operators, CMA-ES's ask and tell
 * with its eigendecomposition, or adding a generation to an archive and drawing from it) and the time spent evaluating it, each generation after the first;
 * the figures are the medians over those generations (the first breeding also loads and compiles
 * the search's code, which the median leaves out). The states a search keeps stay in memory; no folder is written, so writing
 * files counts on neither side. Not thread-safe: one thread runs it.
 */
public final class SearchOverheadBench {
    private SearchOverheadBench() {
    }

    /** Median nanoseconds spent breeding and evaluating one of generations 1 .. generations-1. */
    public record Figures(String algorithm, int population, int generations, double breedNanos, double evaluateNanos) {
        /** Breeding's time over evaluating's. */
        public double ratio() {
            return breedNanos / evaluateNanos;
        }

        /** The figures as {@code key=value} lines, for the bench's output. */
        public Map<String, String> keyValues() {
            Map<String, String> values = new TreeMap<>();
            values.put("search.algorithm", algorithm);
            values.put("search.population", Integer.toString(population));
            values.put("search.generations_timed", Integer.toString(generations - 1));
            values.put("search.breed_ms_per_generation", String.format(java.util.Locale.ROOT, "%.4f",
                    breedNanos / 1e6));
            values.put("search.evaluate_ms_per_generation", String.format(java.util.Locale.ROOT, "%.2f",
                    evaluateNanos / 1e6));
            values.put("search.breed_over_evaluate", String.format(java.util.Locale.ROOT, "%.6f", ratio()));
            return values;
        }
    }

    /** Runs {@code config}'s algorithm for {@code config.generations()} generations on {@code threads} threads. */
    public static Figures measure(RunConfig config, int threads) throws InterruptedException {
        if (config.generations() < 2) {
            throw new IllegalArgumentException("timing breeding needs at least 2 generations");
        }
        Map<Integer, CmaState> kept = new TreeMap<>();
        Map<Integer, String> archives = new TreeMap<>();
        Breeder breeder = Breeders.of(config.ga(), config.genomeLength(), new CmaEsBreeder.States() {
            @Override
            public void save(int generation, CmaState state) {
                kept.put(generation, state);
            }

            @Override
            public CmaState load(int generation) {
                return kept.get(generation);
            }
        }, EvolutionRun.space(config), new Archives() {
            @Override
            public void saveArchive(int generation, String text) {
                archives.put(generation, text);
            }

            @Override
            public Saved loadArchive(int generation) {
                return new Saved(java.nio.file.Path.of("archive-" + generation + ".txt"), archives.get(generation));
            }
        });
        int timed = config.generations() - 1;
        long[] breed = new long[timed];
        long[] evaluate = new long[timed];
        int[] at = {0, 0};
        long[] told = {0};
        Breeder timedBreeder = new Breeder() {
            @Override
            public List<Genome> initialPopulation(int genomeLength, SplittableRandom random) {
                return breeder.initialPopulation(genomeLength, random);
            }

            @Override
            public Offspring breed(Generation previous, SplittableRandom random) {
                long start = System.nanoTime();
                Offspring offspring = breeder.breed(previous, random);
                // A search's own time for a generation: adding the one before to its archive, and breeding.
                breed[at[0]++] = System.nanoTime() - start + told[0];
                return offspring;
            }

            @Override
            public void evaluated(Generation generation) {
                long start = System.nanoTime();
                breeder.evaluated(generation);
                told[0] = System.nanoTime() - start;
            }
        };
        try (ParallelEvaluator parallel = config.ga().algorithm().byBehaviour()
                ? ParallelEvaluator.describing(generation -> new DescribedLife(config.physics(), config.blueprint(),
                        config.lifespan(), config.behaviour().descriptors()), false, threads)
                : new ParallelEvaluator(config.physics(), config.blueprint(), config.lifespan(), threads)) {
            boolean[] timing = {false};
            Evaluator timedEvaluator = new Evaluator() {
                @Override
                public List<Score> evaluate(List<Genome> genomes, Progress progress) throws InterruptedException {
                    return evaluateIndividuals(genomes, progress).stream().map(Individual::score).toList();
                }

                @Override
                public List<Individual> evaluateIndividuals(List<Genome> genomes, Progress progress)
                        throws InterruptedException {
                    long start = System.nanoTime();
                    List<Individual> individuals = parallel.evaluateIndividuals(genomes, progress);
                    if (timing[0]) {
                        evaluate[at[1]++] = System.nanoTime() - start;
                    }
                    return individuals;
                }

                @Override
                public List<Individual> evaluateIndividuals(int generation, List<Genome> genomes, Progress progress)
                        throws InterruptedException {
                    return evaluateIndividuals(genomes, progress);
                }
            };
            Evolution evolution = new Evolution(timedBreeder, timedEvaluator, config.seed());
            Generation current = evolution.first(evolution.randomPopulation(config.genomeLength()),
                    Evaluator.Progress.NONE);
            timing[0] = true;
            while (current.number() < config.generations() - 1) {
                current = evolution.next(current, Evaluator.Progress.NONE);
            }
        }
        return new Figures(config.ga().algorithm().key(), config.ga().populationSize(), config.generations(),
                median(breed), median(evaluate));
    }

    private static double median(long[] values) {
        long[] sorted = values.clone();
        java.util.Arrays.sort(sorted);
        int n = sorted.length;
        return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0;
    }
}
