package net.geneticreanimation.run;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.RunRandom;
import net.geneticreanimation.io.RunConfig;

/**
 * A first population seeded with chosen genomes (such as a creature card's): they take its
 * first places, and the seed's random population, the one a fresh run of {@code config} would
 * start from, fills the rest, so the run is as reproducible as any. Stateless.
 */
public final class SeededPopulation {
    private SeededPopulation() {
    }

    /** {@code config}'s random first population with its first genomes replaced by {@code chosen}, in order. */
    public static List<Genome> of(RunConfig config, List<Genome> chosen) {
        int size = config.ga().populationSize();
        if (chosen.size() > size) {
            throw new IllegalArgumentException(chosen.size() + " genomes chosen for a population of " + size);
        }
        for (Genome genome : chosen) {
            if (genome.length() != config.genomeLength()) {
                throw new IllegalArgumentException("a genome of " + genome.length() + " genes for a run of "
                        + config.genomeLength());
            }
        }
        List<Genome> population = new ArrayList<>(new GeneticAlgorithm(config.ga())
                .initialPopulation(config.genomeLength(), RunRandom.forGeneration(config.seed(), 0)));
        for (int i = 0; i < chosen.size(); i++) {
            population.set(i, chosen.get(i));
        }
        return population;
    }
}
