package net.geneticreanimation.evolution;

import java.util.List;

/**
 * One evaluated generation: its number (from 0) and its individuals in population order.
 * Immutable and thread-safe.
 */
public record Generation(int number, List<Individual> individuals) {
    public Generation {
        if (number < 0) {
            throw new IllegalArgumentException("generation number must be >= 0, was " + number);
        }
        if (individuals.isEmpty()) {
            throw new IllegalArgumentException("a generation needs at least one individual");
        }
        individuals = List.copyOf(individuals);
    }

    /** The fittest individual; ties go to the earliest in population order. */
    public Individual best() {
        return individuals.get(bestIndex());
    }

    /** The index of the fittest individual; ties go to the earliest. */
    public int bestIndex() {
        int best = 0;
        for (int i = 1; i < individuals.size(); i++) {
            if (individuals.get(i).fitness() > individuals.get(best).fitness()) {
                best = i;
            }
        }
        return best;
    }

    public FitnessStats stats() {
        return FitnessStats.of(individuals);
    }

    public int size() {
        return individuals.size();
    }
}
