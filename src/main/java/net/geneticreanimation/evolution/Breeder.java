package net.geneticreanimation.evolution;

import java.util.List;
import java.util.SplittableRandom;

/**
 * What makes each generation's genomes: the genetic algorithm, or another search (an
 * {@link Algorithm}). Given the same generation and generator it gives the same genomes, so a
 * run is a function of its seed and settings.
 */
public interface Breeder {
    /** The first population of {@code genomeLength} genes each. */
    List<Genome> initialPopulation(int genomeLength, SplittableRandom random);

    /** The next population, bred from the evaluated {@code previous}. */
    Offspring breed(Generation previous, SplittableRandom random);

    /**
     * Hears that {@code generation} was evaluated, before the run records it: a search that keeps
     * an archive adds the generation to it here. By default nothing.
     */
    default void evaluated(Generation generation) {
    }
}
