package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;

/**
 * A generation's individuals ranked by fitness, fittest first (failed ones last, ties in file
 * order), as the population table and the thumbnail grid show them. Immutable.
 *
 * @param order the individuals' indices in the generation, fittest first
 */
record PopulationRanks(List<Integer> order) {
    PopulationRanks {
        order = List.copyOf(order);
    }

    static PopulationRanks of(Generation generation) {
        List<Individual> individuals = generation.individuals();
        List<Integer> order = new ArrayList<>(individuals.size());
        for (int i = 0; i < individuals.size(); i++) {
            order.add(i);
        }
        order.sort((a, b) -> {
            Individual x = individuals.get(a);
            Individual y = individuals.get(b);
            if (x.score().failed() != y.score().failed()) {
                return x.score().failed() ? 1 : -1;
            }
            int byFitness = Double.compare(y.fitness(), x.fitness());
            return byFitness != 0 ? byFitness : Integer.compare(a, b);
        });
        return new PopulationRanks(order);
    }

    /** The 0-based rank of individual {@code index}. */
    int rankOf(int index) {
        return order.indexOf(index);
    }

    /** The individual ranked {@code rank} (0: the fittest). */
    int at(int rank) {
        return order.get(rank);
    }

    int size() {
        return order.size();
    }
}
