package net.geneticreanimation.evolution;

import java.util.Objects;

/**
 * An evaluated genome. Immutable and thread-safe.
 */
public record Individual(Genome genome, Score score) {
    public Individual {
        Objects.requireNonNull(genome, "genome");
        Objects.requireNonNull(score, "score");
    }

    public double fitness() {
        return score.fitness();
    }
}
