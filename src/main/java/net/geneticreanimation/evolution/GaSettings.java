package net.geneticreanimation.evolution;

/**
 * The genetic algorithm's parameters. Immutable; validated on construction.
 *
 * @param populationSize individuals per generation, at least 2
 * @param crossoverRate  share of the population made by crossover, in [0, 1]
 * @param mutationRate   probability that one gene is replaced, in [0, 1]
 * @param tournamentSize individuals drawn (with replacement) per tournament, at least 1
 * @param eliteCount     fittest individuals copied unchanged, in [0, populationSize]
 * @param selection      how parents and copies are picked
 * @param crossover      how two parents make a child
 * @param mutation       how a touched gene changes
 * @param mutationSigma  the Gaussian mutation's step, in (0, {@link MutationKind#MAX_SIGMA}]
 * @param algorithm      the search that breeds each generation; only {@link Algorithm#GA} reads the operators
 * @param cmaSigma       CMA-ES's first step size, in (0, {@link #MAX_CMA_SIGMA}]
 */
public record GaSettings(int populationSize, double crossoverRate, double mutationRate,
                         int tournamentSize, int eliteCount, SelectionKind selection, CrossoverKind crossover,
                         MutationKind mutation, double mutationSigma, Algorithm algorithm, double cmaSigma) {
    /** CMA-ES's default first step size: a third of the gene range's half width. */
    public static final double DEFAULT_CMA_SIGMA = 0.3;
    /** The largest first step size of CMA-ES: the width of the gene range. */
    public static final double MAX_CMA_SIGMA = 2.0;
    /** The Gaussian mutation's default step. */
    public static final double DEFAULT_MUTATION_SIGMA = 0.1;
    public static final int MIN_POPULATION = 2;
    /**
     * The original's defaults: population 10, crossover 0.7, mutation 0.01, tournament 3, elite 1;
     * tournament selection, one-point crossover, uniform mutation; the genetic algorithm.
     */
    public static final GaSettings ORIGINAL = new GaSettings(10, 0.7, 0.01, 3, 1, SelectionKind.TOURNAMENT,
            CrossoverKind.ONE_POINT, MutationKind.UNIFORM, DEFAULT_MUTATION_SIGMA, Algorithm.GA, DEFAULT_CMA_SIGMA);

    /** More than any population a tournament is drawn from in practice; settings are refused above it. */
    public static final int MAX_TOURNAMENT_SIZE = 1000;

    public GaSettings {
        if (populationSize < MIN_POPULATION) {
            throw new IllegalArgumentException("population must be at least 2, was " + populationSize);
        }
        requireRate("crossover rate", crossoverRate);
        requireRate("mutation rate", mutationRate);
        if (tournamentSize < 1) {
            throw new IllegalArgumentException("tournament size must be at least 1, was " + tournamentSize);
        }
        if (eliteCount < 0 || eliteCount > populationSize) {
            throw new IllegalArgumentException(
                    "elite must be in [0, population " + populationSize + "], was " + eliteCount);
        }
        java.util.Objects.requireNonNull(selection, "selection");
        java.util.Objects.requireNonNull(crossover, "crossover");
        java.util.Objects.requireNonNull(mutation, "mutation");
        MutationKind.requireSigma(mutationSigma);
        java.util.Objects.requireNonNull(algorithm, "algorithm");
        String cmaProblem = cmaSigmaProblem(cmaSigma);
        if (cmaProblem != null) {
            throw new IllegalArgumentException("CMA-ES sigma " + cmaProblem);
        }
    }

    /** Why {@code sigma} is not a first step size of CMA-ES, or null if it is: the one place that rule lives. */
    public static String cmaSigmaProblem(double sigma) {
        return sigma > 0 && sigma <= MAX_CMA_SIGMA ? null : "must be in (0, " + MAX_CMA_SIGMA + "], was " + sigma;
    }

    /** How many genomes of each generation after the first are new: all but the elite (all for other searches). */
    public int newcomersPerGeneration() {
        return algorithm == Algorithm.GA ? populationSize - Math.min(eliteCount, populationSize) : populationSize;
    }

    /** These settings with another population size (and the elite cut to fit it). */
    public GaSettings withPopulation(int size) {
        return toBuilder().populationSize(size).eliteCount(Math.min(eliteCount, size)).build();
    }

    /** A builder that starts from the original's defaults ({@link #ORIGINAL}): set only what differs. */
    public static Builder builder() {
        return new Builder(ORIGINAL);
    }

    /** A builder that starts from these settings. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /**
     * GA settings by name, one component at a time, the others as they started; {@link #build}
     * checks them all. Not thread-safe: a builder belongs to the code that fills it.
     */
    public static final class Builder {
        private int populationSize;
        private double crossoverRate;
        private double mutationRate;
        private int tournamentSize;
        private int eliteCount;
        private SelectionKind selection;
        private CrossoverKind crossover;
        private MutationKind mutation;
        private double mutationSigma;
        private Algorithm algorithm;
        private double cmaSigma;

        private Builder(GaSettings from) {
            populationSize = from.populationSize;
            crossoverRate = from.crossoverRate;
            mutationRate = from.mutationRate;
            tournamentSize = from.tournamentSize;
            eliteCount = from.eliteCount;
            selection = from.selection;
            crossover = from.crossover;
            mutation = from.mutation;
            mutationSigma = from.mutationSigma;
            algorithm = from.algorithm;
            cmaSigma = from.cmaSigma;
        }

        public Builder populationSize(int value) {
            populationSize = value;
            return this;
        }

        public Builder crossoverRate(double value) {
            crossoverRate = value;
            return this;
        }

        public Builder mutationRate(double value) {
            mutationRate = value;
            return this;
        }

        public Builder tournamentSize(int value) {
            tournamentSize = value;
            return this;
        }

        public Builder eliteCount(int value) {
            eliteCount = value;
            return this;
        }

        public Builder selection(SelectionKind value) {
            selection = value;
            return this;
        }

        public Builder crossover(CrossoverKind value) {
            crossover = value;
            return this;
        }

        public Builder mutation(MutationKind value) {
            mutation = value;
            return this;
        }

        public Builder mutationSigma(double value) {
            mutationSigma = value;
            return this;
        }

        public Builder algorithm(Algorithm value) {
            algorithm = value;
            return this;
        }

        public Builder cmaSigma(double value) {
            cmaSigma = value;
            return this;
        }

        /** The settings, checked: an {@link IllegalArgumentException} names the first problem. */
        public GaSettings build() {
            return new GaSettings(populationSize, crossoverRate, mutationRate, tournamentSize, eliteCount, selection,
                    crossover, mutation, mutationSigma, algorithm, cmaSigma);
        }
    }

    private static void requireRate(String name, double rate) {
        if (!(rate >= 0.0 && rate <= 1.0)) {
            throw new IllegalArgumentException(name + " must be in [0, 1], was " + rate);
        }
    }
}
