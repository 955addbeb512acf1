package net.geneticreanimation.evolution;

import java.util.random.RandomGenerator;

/**
 * The original's mutation: every gene, independently with probability {@code rate}, is
 * replaced by a new uniform value in [-1, 1). Stateless and thread-safe.
 */
public record Mutation(double rate) {
    public Mutation {
        if (!(rate >= 0.0 && rate <= 1.0)) {
            throw new IllegalArgumentException("mutation rate must be in [0, 1], was " + rate);
        }
    }

    public Genome mutate(Genome genome, RandomGenerator random) {
        double[] genes = genome.genes();
        for (int i = 0; i < genes.length; i++) {
            if (random.nextDouble() < rate) {
                genes[i] = Genome.randomGene(random);
            }
        }
        return new Genome(genes);
    }
}
