package net.geneticreanimation.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.evolution.Breeder;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Offspring;

/**
 * CMA-ES as a {@link Breeder}: generation g is λ points drawn from the state of generation g,
 * each gene clipped to [-1, 1] (the genome evaluated); the state of generation g + 1 is the
 * state of g told generation g's clipped genomes and their fitness. Telling the clipped genomes
 * (what was evaluated) rather than the points drawn keeps the state a function of the saved
 * generations alone. Generation 0's state is the mean 0 (the middle of the gene range) with
 * step size {@code sigma} and C = I, whatever the first population (a start population is told
 * as drawn from it). A failed creature's fitness is the lowest, so it ranks last.
 *
 * <p>Each state is handed to {@link States#save} as it is made, and one not made in this
 * breeder's life (a resumed run) is asked of {@link States#load}. Not thread-safe.
 */
public final class CmaEsBreeder implements Breeder {
    /** Where the states of a run are kept. */
    public interface States {
        /** Keeps the state of generation {@code generation} (that generation is drawn from it). */
        void save(int generation, CmaState state);

        /** The state of generation {@code generation}, kept earlier. */
        CmaState load(int generation);
    }

    private final CmaEs cma;
    private final double sigma;
    private final States states;
    private int knownGeneration = -1;
    private CmaState known;

    /**
     * @param genomeLength the dimensions
     * @param lambda       points per generation (the population)
     * @param sigma        the first step size
     */
    public CmaEsBreeder(int genomeLength, int lambda, double sigma, States states) {
        this.cma = new CmaEs(genomeLength, lambda);
        this.sigma = sigma;
        this.states = states;
    }

    private CmaState first() {
        return cma.initial(new double[cma.dimensions()], sigma);
    }

    @Override
    public List<Genome> initialPopulation(int genomeLength, SplittableRandom random) {
        CmaState state = first();
        remember(0, state);
        return clipped(cma.ask(state, random));
    }

    @Override
    public Offspring breed(Generation previous, SplittableRandom random) {
        CmaState before = stateOf(previous.number());
        List<Individual> individuals = previous.individuals();
        double[][] points = new double[individuals.size()][];
        double[] fitness = new double[individuals.size()];
        for (int k = 0; k < points.length; k++) {
            points[k] = individuals.get(k).genome().genes();
            fitness[k] = individuals.get(k).fitness();
        }
        CmaState after = cma.tell(before, points, fitness);
        remember(previous.number() + 1, after);
        return new Offspring(List.of(), clipped(cma.ask(after, random)));
    }

    private CmaState stateOf(int generation) {
        if (generation == knownGeneration) {
            return known;
        }
        CmaState state = generation == 0 ? first() : states.load(generation);
        if (state.dimensions() != cma.dimensions()) {
            throw new IllegalArgumentException("the state of generation " + generation + " has "
                    + state.dimensions() + " dimensions, the genomes " + cma.dimensions());
        }
        return state;
    }

    private void remember(int generation, CmaState state) {
        states.save(generation, state);
        knownGeneration = generation;
        known = state;
    }

    private static List<Genome> clipped(double[][] points) {
        List<Genome> genomes = new ArrayList<>(points.length);
        for (double[] point : points) {
            double[] genes = Arrays.copyOf(point, point.length);
            for (int i = 0; i < genes.length; i++) {
                genes[i] = Math.max(Genome.MIN_GENE, Math.min(Genome.MAX_GENE, genes[i]));
            }
            genomes.add(new Genome(genes));
        }
        return genomes;
    }
}
