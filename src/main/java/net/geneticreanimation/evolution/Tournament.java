package net.geneticreanimation.evolution;

import java.util.List;
import java.util.random.RandomGenerator;

/**
 * Tournament selection as in the original: draw {@code size} individuals uniformly at random
 * with replacement and keep the fittest; a tie goes to the later draw. Stateless and
 * thread-safe; the random source is passed in.
 */
public record Tournament(int size) {
    public Tournament {
        if (size < 1) {
            throw new IllegalArgumentException("tournament size must be at least 1, was " + size);
        }
    }

    /** The index of the winner among {@code population}. */
    public int selectIndex(List<Individual> population, RandomGenerator random) {
        int winner = random.nextInt(population.size());
        for (int draw = 1; draw < size; draw++) {
            int challenger = random.nextInt(population.size());
            if (population.get(challenger).fitness() >= population.get(winner).fitness()) {
                winner = challenger;
            }
        }
        return winner;
    }

    public Individual select(List<Individual> population, RandomGenerator random) {
        return population.get(selectIndex(population, random));
    }
}
