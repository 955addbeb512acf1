package net.geneticreanimation.evolution;

import java.util.Objects;

/**
 * An evaluated genome: its score and, when the evaluation measured it, its {@link Behaviour}.
 * Immutable and thread-safe.
 */
public record Individual(Genome genome, Score score, Behaviour behaviour) {
    public Individual {
        Objects.requireNonNull(genome, "genome");
        Objects.requireNonNull(score, "score");
        Objects.requireNonNull(behaviour, "behaviour");
    }

    /** An individual whose behaviour was not measured. */
    public Individual(Genome genome, Score score) {
        this(genome, score, Behaviour.NONE);
    }

    public double fitness() {
        return score.fitness();
    }
}
