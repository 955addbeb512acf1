package net.geneticreanimation.evolution;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.base.Refusal;

/**
 * The genetic algorithm's parameters, each setting declared here once ({@link Parameter}: key,
 * range, default, help), the ranges checked by those declarations and the rule between them
 * ({@link #problem}) kept here. Build one with {@link #builder}, which starts from the
 * defaults. Immutable; validated on construction.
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
    /** The largest population: more than any run needs, and the most a population file holds. */
    public static final int MAX_POPULATION = 100_000;
    /** More than any population a tournament is drawn from in practice; settings are refused above it. */
    public static final int MAX_TOURNAMENT_SIZE = 1000;

    public static final Parameter POPULATION = Parameter.whole("population", MIN_POPULATION, MAX_POPULATION, "10", "N",
            "Individuals per generation.");
    public static final Parameter CROSSOVER_RATE = Parameter.decimal("crossover-rate", 0, 1, "0.7", "RATE",
            "Share of each new generation made by crossover.").labelled("crossover (0-1)");
    public static final Parameter MUTATION_RATE = Parameter.decimal("mutation-rate", 0, 1, "0.01", "RATE",
            "Probability that one weight is replaced by a new random one.").labelled("mutation (per gene)");
    public static final Parameter TOURNAMENT_SIZE = Parameter.whole("tournament-size", 1, MAX_TOURNAMENT_SIZE, "3",
            "N", "Individuals drawn (with replacement) per tournament.");
    public static final Parameter ELITE = Parameter.whole("elite", 0, MAX_POPULATION, "1", "N",
            "Fittest individuals copied unchanged into the next generation, at most the population.");
    public static final Parameter SELECTION = Parameter.typed("selection", "tournament", "KIND",
            "How parents (and the copies that fill up a generation) are picked: "
            + Keyed.described(List.of(SelectionKind.values()), SelectionKind::description, " or ") + ".");
    public static final Parameter CROSSOVER = Parameter.typed("crossover", "one-point", "KIND",
            "How two parents make a child: "
            + Keyed.described(List.of(CrossoverKind.values()), CrossoverKind::description, " or ") + ".");
    public static final Parameter MUTATION = Parameter.typed("mutation", "uniform", "KIND",
            "How a weight that mutation-rate picks changes: "
            + Keyed.described(List.of(MutationKind.values()), MutationKind::description, " or ") + ".");
    public static final Parameter MUTATION_SIGMA = Parameter.decimal("mutation-sigma", 0, MutationKind.MAX_SIGMA,
            Double.toString(DEFAULT_MUTATION_SIGMA), "SIGMA",
            "Standard deviation of the Gaussian mutation's step (mutation=gaussian), above 0.");
    public static final Parameter ALGORITHM = Parameter.typed("algorithm", "ga", "NAME",
            "The search that breeds each generation: "
            + Keyed.described(List.of(Algorithm.values()), Algorithm::description, " or ") + ". See docs/search.md.");
    public static final Parameter CMA_ES_SIGMA = Parameter.decimal("cma-es-sigma", 0, MAX_CMA_SIGMA,
            Double.toString(DEFAULT_CMA_SIGMA), "SIGMA",
            "CMA-ES's first step size (algorithm=cma-es), in gene units, above 0.");

    /**
     * The original's defaults, as the declarations above give them: population 10, crossover
     * 0.7, mutation 0.01, tournament 3, elite 1; tournament selection, one-point crossover,
     * uniform mutation; the genetic algorithm.
     */
    public static final GaSettings ORIGINAL = new GaSettings(POPULATION.defaultWhole(), CROSSOVER_RATE.defaultDecimal(),
            MUTATION_RATE.defaultDecimal(), TOURNAMENT_SIZE.defaultWhole(), ELITE.defaultWhole(),
            Keyed.byKey(SelectionKind.class, SELECTION.defaultText()).orElseThrow(),
            Keyed.byKey(CrossoverKind.class, CROSSOVER.defaultText()).orElseThrow(),
            Keyed.byKey(MutationKind.class, MUTATION.defaultText()).orElseThrow(), MUTATION_SIGMA.defaultDecimal(),
            Keyed.byKey(Algorithm.class, ALGORITHM.defaultText()).orElseThrow(), CMA_ES_SIGMA.defaultDecimal());

    public GaSettings {
        POPULATION.check(populationSize);
        CROSSOVER_RATE.check(crossoverRate);
        MUTATION_RATE.check(mutationRate);
        TOURNAMENT_SIZE.check(tournamentSize);
        ELITE.check(eliteCount);
        Refusal.check(problem(populationSize, eliteCount));
        Objects.requireNonNull(selection, "selection");
        Objects.requireNonNull(crossover, "crossover");
        Objects.requireNonNull(mutation, "mutation");
        MutationKind.requireSigma(mutationSigma);
        Objects.requireNonNull(algorithm, "algorithm");
        String cmaProblem = cmaSigmaProblem(cmaSigma);
        if (cmaProblem != null) {
            throw new IllegalArgumentException("CMA-ES sigma " + cmaProblem);
        }
    }

    /** The rule between these settings, kept here once: the elite is at most the population. */
    public static Optional<Refusal> problem(int populationSize, int eliteCount) {
        return eliteCount <= populationSize ? Optional.empty() : Optional.of(Refusal.of(ELITE.key() + " must be in 0.."
                + populationSize + ", was " + eliteCount, ELITE, POPULATION));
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

        /** Why these values do not go together, if they do not: the record's own rule ({@link GaSettings#problem}). */
        public Optional<Refusal> problem() {
            return GaSettings.problem(populationSize, eliteCount);
        }

        /** The settings, checked: an {@link IllegalArgumentException} names the first problem. */
        public GaSettings build() {
            return new GaSettings(populationSize, crossoverRate, mutationRate, tournamentSize, eliteCount, selection,
                    crossover, mutation, mutationSigma, algorithm, cmaSigma);
        }
    }
}
