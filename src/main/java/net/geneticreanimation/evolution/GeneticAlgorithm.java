package net.geneticreanimation.evolution;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

/**
 * The original's generation step:
 * <ol>
 * <li>copy the {@code eliteCount} fittest individuals, with their scores;</li>
 * <li>while fewer than {@code population × crossoverRate} crossover slots are used (counted
 *     in steps of two), pick two parents by tournament and add crossover(p1, p2) and
 *     crossover(p2, p1), never beyond the population size;</li>
 * <li>fill up with tournament winners (copies);</li>
 * <li>mutate everyone but the elite.</li>
 * </ol>
 * With the defaults that is 1 elite + 8 children + 1 copy. Parents and copies are picked by the
 * settings' {@link SelectionKind}, children made by its {@link CrossoverKind} and mutated by its
 * {@link MutationKind}; the defaults are the original's tournament, one-point cut and uniform reset.
 *
 * <p>Randomness: the caller passes one generator per generation. Parents are drawn from it in
 * a fixed order, and each newcomer's crossover and mutation use a generator split from it in
 * population order, so the result depends on the seed and the input alone. Stateless apart
 * from its settings; thread-safe.
 */
public final class GeneticAlgorithm implements Breeder {
    private final GaSettings settings;

    public GeneticAlgorithm(GaSettings settings) {
        this.settings = settings;
    }

    public GaSettings settings() {
        return settings;
    }

    /** A random first population of {@code genomeLength} genes each; one split generator per genome. */
    @Override
    public List<Genome> initialPopulation(int genomeLength, SplittableRandom random) {
        return Genome.randomPopulation(settings.populationSize(), genomeLength, random);
    }

    /** Breeds the next population from an evaluated one. */
    @Override
    public Offspring breed(Generation previous, SplittableRandom random) {
        List<Individual> parents = previous.individuals();
        int size = settings.populationSize();
        List<Individual> elite = elite(parents, Math.min(settings.eliteCount(), size));

        List<Genome> unmutated = new ArrayList<>(size - elite.size());
        int children = crossoverChildren(size, settings.crossoverRate(), elite.size());
        while (unmutated.size() < children) {
            Genome first = select(parents, random).genome();
            Genome second = select(parents, random).genome();
            unmutated.add(settings.crossover().cross(first, second, random));
            if (unmutated.size() < children) {
                unmutated.add(settings.crossover().cross(second, first, random));
            }
        }
        while (elite.size() + unmutated.size() < size) {
            unmutated.add(select(parents, random).genome());
        }

        List<Genome> newcomers = new ArrayList<>(unmutated.size());
        for (Genome genome : unmutated) {
            newcomers.add(settings.mutation().mutate(genome, settings.mutationRate(), settings.mutationSigma(),
                    random.split()));
        }
        return new Offspring(elite, newcomers);
    }

    private Individual select(List<Individual> parents, SplittableRandom random) {
        return settings.selection().select(parents, settings.tournamentSize(), random);
    }

    /**
     * How many children crossover makes: pairs are added while fewer than
     * {@code size × rate} slots are used, counting two per pair, but never beyond the room the
     * elite leaves (the original could overshoot; here the last pair may give one child).
     */
    static int crossoverChildren(int size, double rate, int elite) {
        int slots = 0;
        while (slots < size * rate) {
            slots += 2;
        }
        return Math.min(slots, size - elite);
    }

    /** The {@code count} fittest, best first; ties keep population order. */
    static List<Individual> elite(List<Individual> population, int count) {
        return IntStream.of(bestFirst(population)).limit(count).mapToObj(population::get).toList();
    }

    /** The indices of {@code population}, fittest first; ties keep population order. */
    static int[] bestFirst(List<Individual> population) {
        return IntStream.range(0, population.size())
                .boxed()
                .sorted(Comparator.<Integer>comparingDouble(i -> population.get(i).fitness()).reversed()
                        .thenComparing(Comparator.naturalOrder()))
                .mapToInt(Integer::intValue)
                .toArray();
    }
}
