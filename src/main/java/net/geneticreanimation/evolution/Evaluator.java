package net.geneticreanimation.evolution;

import java.util.List;

/**
 * Gives genomes their scores. The genetic algorithm sees fitness only through this; how (and
 * on how many threads) the simulation runs is the implementation's business. Implementations
 * must be deterministic: the same genome always gets the same score, whatever the order or
 * the parallelism.
 */
public interface Evaluator {
    /**
     * Scores every genome, results in the order of {@code genomes}.
     *
     * @param progress told after each finished evaluation (from any thread)
     * @throws InterruptedException if the calling thread is interrupted while waiting
     */
    List<Score> evaluate(List<Genome> genomes, Progress progress) throws InterruptedException;

    /**
     * Scores the genomes of generation {@code generation}: as {@link #evaluate(List, Progress)}
     * unless the world {@link #variesByGeneration varies}, when each generation has its own.
     */
    default List<Score> evaluate(int generation, List<Genome> genomes, Progress progress) throws InterruptedException {
        return evaluate(genomes, progress);
    }

    /**
     * Whether the world genomes are scored in changes with the generation: then an elite's score
     * from an earlier generation says nothing of this one's world, and it is scored again.
     */
    default boolean variesByGeneration() {
        return false;
    }

    /**
     * As {@link #evaluate(List, Progress)}, each genome with its score and, if this evaluator
     * measures it, its {@link Behaviour} (by default none).
     */
    default List<Individual> evaluateIndividuals(List<Genome> genomes, Progress progress) throws InterruptedException {
        return individuals(genomes, evaluate(genomes, progress));
    }

    /** As {@link #evaluate(int, List, Progress)}, each genome with its score and behaviour. */
    default List<Individual> evaluateIndividuals(int generation, List<Genome> genomes, Progress progress)
            throws InterruptedException {
        return individuals(genomes, evaluate(generation, genomes, progress));
    }

    private static List<Individual> individuals(List<Genome> genomes, List<Score> scores) {
        List<Individual> individuals = new java.util.ArrayList<>(genomes.size());
        for (int i = 0; i < genomes.size(); i++) {
            individuals.add(new Individual(genomes.get(i), scores.get(i)));
        }
        return individuals;
    }

    /** Receives the number of finished evaluations; must be thread-safe. */
    @FunctionalInterface
    interface Progress {
        Progress NONE = done -> { };

        void finished(int done);
    }
}
