package net.geneticreanimation.evolution;

import java.util.ArrayList;
import java.util.List;

/**
 * Runs generations: evaluates a first population, then breeds and evaluates one generation
 * after another. Each generation's randomness comes from {@link RunRandom} (seed and number),
 * and evaluation goes through the {@link Evaluator}, so a run is a pure function of its seed,
 * settings and starting population.
 *
 * <p>Runs on the calling thread (the evaluator may use others); interrupting that thread
 * abandons the generation in progress. Not thread-safe.
 */
public final class Evolution {
    private final Breeder algorithm;
    private final Evaluator evaluator;
    private final long seed;

    public Evolution(Breeder algorithm, Evaluator evaluator, long seed) {
        this.algorithm = algorithm;
        this.evaluator = evaluator;
        this.seed = seed;
    }

    /** A random first population for genomes of {@code genomeLength} genes, drawn from generation 0's generator. */
    public List<Genome> randomPopulation(int genomeLength) {
        return algorithm.initialPopulation(genomeLength, RunRandom.forGeneration(seed, 0));
    }

    /** Evaluates a first population as generation 0. */
    public Generation first(List<Genome> population, Evaluator.Progress progress) throws InterruptedException {
        return told(new Generation(0, evaluator.evaluateIndividuals(0, population, progress)));
    }

    /**
     * The genomes of the generation after {@code previous}, in the order it holds them (the
     * elite, then the newcomers), without evaluating them: what a saved generation must hold if
     * it was bred from the one saved before it.
     */
    public List<Genome> genomesAfter(Generation previous) {
        Offspring offspring = breed(previous);
        List<Genome> genomes = new ArrayList<>(offspring.elite().size() + offspring.newcomers().size());
        offspring.elite().forEach(individual -> genomes.add(individual.genome()));
        genomes.addAll(offspring.newcomers());
        return genomes;
    }

    private Offspring breed(Generation previous) {
        return algorithm.breed(previous, RunRandom.forGeneration(seed, previous.number() + 1));
    }

    /** Breeds and evaluates the generation after {@code previous}. */
    public Generation next(Generation previous, Evaluator.Progress progress) throws InterruptedException {
        int number = previous.number() + 1;
        Offspring offspring = breed(previous);
        if (evaluator.variesByGeneration()) {
            // A new world: the elite is scored in it too, so every score of a generation is of its world.
            List<Genome> all = new ArrayList<>(offspring.elite().size() + offspring.newcomers().size());
            offspring.elite().forEach(individual -> all.add(individual.genome()));
            all.addAll(offspring.newcomers());
            return told(new Generation(number, evaluator.evaluateIndividuals(number, all, progress)));
        }
        List<Individual> individuals = new ArrayList<>(offspring.elite());
        individuals.addAll(evaluator.evaluateIndividuals(offspring.newcomers(), progress));
        return told(new Generation(number, individuals));
    }

    private Generation told(Generation generation) {
        algorithm.evaluated(generation);
        return generation;
    }
}
