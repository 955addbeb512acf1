package net.geneticreanimation.evolution;

import java.util.random.RandomGenerator;
import net.geneticreanimation.base.Keyed;

/**
 * How a newcomer's genes change, by the name the {@code mutation} setting uses. Every gene,
 * independently and in order, is touched with probability {@code mutation-rate}; the kind says
 * how. {@link #UNIFORM} is the original's and draws exactly what {@link Mutation} draws.
 * Stateless and thread-safe.
 */
public enum MutationKind implements Keyed {
    /** The original's: a touched gene is replaced by a new uniform value in [-1, 1). */
    UNIFORM("uniform", "the original's: a new uniform weight in [-1, 1)") {
        @Override
        public Genome mutate(Genome genome, double rate, double sigma, RandomGenerator random) {
            return new Mutation(rate).mutate(genome, random);
        }
    },
    /**
     * A touched gene moves by sigma times a standard normal draw ({@link RandomGenerator#nextGaussian()}),
     * clipped to [-1, 1].
     */
    GAUSSIAN("gaussian", "the weight plus a normal step of mutation-sigma, clipped to [-1, 1]") {
        @Override
        public Genome mutate(Genome genome, double rate, double sigma, RandomGenerator random) {
            requireRate(rate);
            requireSigma(sigma);
            double[] genes = genome.genes();
            for (int i = 0; i < genes.length; i++) {
                if (random.nextDouble() < rate) {
                    double moved = genes[i] + sigma * random.nextGaussian();
                    genes[i] = Math.max(Genome.MIN_GENE, Math.min(Genome.MAX_GENE, moved));
                }
            }
            return new Genome(genes);
        }
    };

    /** The largest mutation sigma: the width of the gene range. */
    public static final double MAX_SIGMA = 2.0;

    private final String key;
    private final String description;

    MutationKind(String key, String description) {
        this.key = key;
        this.description = description;
    }

    /**
     * The mutant of {@code genome}.
     *
     * @param rate  probability that one gene is touched, in [0, 1]
     * @param sigma the Gaussian step's standard deviation, in (0, {@link #MAX_SIGMA}]; only {@link #GAUSSIAN} uses it
     */
    public abstract Genome mutate(Genome genome, double rate, double sigma, RandomGenerator random);

    /** Why {@code sigma} is not a mutation sigma, or null if it is: the one place that rule lives. */
    public static String sigmaProblem(double sigma) {
        return sigma > 0 && sigma <= MAX_SIGMA ? null : "must be in (0, " + MAX_SIGMA + "], was " + sigma;
    }

    static void requireSigma(double sigma) {
        String problem = sigmaProblem(sigma);
        if (problem != null) {
            throw new IllegalArgumentException("mutation sigma " + problem);
        }
    }

    private static void requireRate(double rate) {
        GaSettings.MUTATION_RATE.check(rate);
    }

    /** The name the {@code mutation} setting uses. */
    public String key() {
        return key;
    }

    /** What it does, in a few words, for help texts. */
    public String description() {
        return description;
    }
}
