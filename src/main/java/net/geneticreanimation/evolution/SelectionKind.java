package net.geneticreanimation.evolution;

import java.util.List;
import java.util.random.RandomGenerator;
import net.geneticreanimation.base.Keyed;

/**
 * How the genetic algorithm picks a parent (or a survivor copied unchanged), by the name the
 * {@code selection} setting uses. Each kind owns its draw; {@link #TOURNAMENT} is the original's
 * and draws exactly what {@link Tournament} draws. Failed individuals ({@link Score#failed}) have
 * the lowest fitness, so they lose every tournament, take the lowest rank and get no roulette
 * share unless every individual failed. Stateless and thread-safe.
 */
public enum SelectionKind implements Keyed {
    /** The original's: {@code tournament-size} draws with replacement, the fittest kept (a tie to the later draw). */
    TOURNAMENT("tournament", "the original's: the fittest of tournament-size draws") {
        @Override
        public int selectIndex(List<Individual> population, int tournamentSize, RandomGenerator random) {
            return new Tournament(tournamentSize).selectIndex(population, random);
        }
    },
    /**
     * Linear rank: sorted from worst to best (ties in population order), the individual of rank
     * r (1 the worst, n the best) is drawn with probability r / (n (n + 1) / 2).
     */
    RANK("rank", "linear rank, the best n times as likely as the worst") {
        @Override
        public int selectIndex(List<Individual> population, int tournamentSize, RandomGenerator random) {
            int n = population.size();
            int[] bestFirst = GeneticAlgorithm.bestFirst(population);
            long draw = random.nextLong((long) n * (n + 1) / 2);
            // The best has weight n, the worst 1.
            for (int i = 0; i < n; i++) {
                draw -= n - i;
                if (draw < 0) {
                    return bestFirst[i];
                }
            }
            throw new AssertionError("a rank draw below the total always lands");
        }
    },
    /**
     * Fitness-proportionate: each completed individual's weight is its fitness minus the lowest
     * completed fitness of the generation (so the worst has none); failed ones weigh nothing.
     * When all weights are 0 (one fitness, or every individual failed) the draw is uniform among
     * the completed individuals (among all if every one failed).
     */
    ROULETTE("roulette", "fitness-proportionate, on fitness minus the generation's worst") {
        @Override
        public int selectIndex(List<Individual> population, int tournamentSize, RandomGenerator random) {
            int n = population.size();
            double worst = Double.POSITIVE_INFINITY;
            int completed = 0;
            for (Individual individual : population) {
                if (!individual.score().failed()) {
                    worst = Math.min(worst, individual.fitness());
                    completed++;
                }
            }
            double total = 0;
            for (Individual individual : population) {
                total += weight(individual, worst);
            }
            if (total > 0) {
                double draw = random.nextDouble() * total;
                int last = 0;
                for (int i = 0; i < n; i++) {
                    double w = weight(population.get(i), worst);
                    if (w > 0) {
                        last = i;
                        draw -= w;
                        if (draw < 0) {
                            return i;
                        }
                    }
                }
                return last; // rounding left a sliver past the last share
            }
            if (completed == 0) {
                return random.nextInt(n);
            }
            int pick = random.nextInt(completed);
            for (int i = 0; i < n; i++) {
                if (!population.get(i).score().failed() && pick-- == 0) {
                    return i;
                }
            }
            throw new AssertionError("a pick below the completed count always lands");
        }

        private static double weight(Individual individual, double worst) {
            return individual.score().failed() ? 0 : individual.fitness() - worst;
        }
    },
    /** Any individual, equally likely: no selection pressure (a baseline). */
    UNIFORM("uniform", "any individual, equally likely") {
        @Override
        public int selectIndex(List<Individual> population, int tournamentSize, RandomGenerator random) {
            return random.nextInt(population.size());
        }
    };

    private final String key;
    private final String description;

    SelectionKind(String key, String description) {
        this.key = key;
        this.description = description;
    }

    /** The index of the individual picked from {@code population}; {@code tournamentSize} is for {@link #TOURNAMENT}. */
    public abstract int selectIndex(List<Individual> population, int tournamentSize, RandomGenerator random);

    public Individual select(List<Individual> population, int tournamentSize, RandomGenerator random) {
        return population.get(selectIndex(population, tournamentSize, random));
    }

    /** The name the {@code selection} setting uses. */
    public String key() {
        return key;
    }

    /** What it does, in a few words, for help texts. */
    public String description() {
        return description;
    }
}
