package net.geneticreanimation.evolution;

/**
 * The outcome of one evaluation: a finite fitness, and whether the simulation broke.
 *
 * <p>A broken simulation (non-finite state, or a body beyond the sane bound) is never dropped:
 * it scores {@link #FAILED_FITNESS}, which is far below anything a working animal can reach, so
 * selection never prefers it and a saved file keeps the fact that it failed. Immutable.
 *
 * @param fitness finite fitness; {@link #FAILED_FITNESS} exactly when failed
 * @param failed  whether the simulation broke
 */
public record Score(double fitness, boolean failed) {
    /**
     * The fitness of a failed creature. The simulation stops a creature that goes beyond
     * 10^5 original pixels from the origin, so no working animal scores below -2·10^5.
     */
    public static final double FAILED_FITNESS = -1.0e9;

    public Score {
        if (!Double.isFinite(fitness)) {
            throw new IllegalArgumentException("fitness must be finite, was " + fitness);
        }
        if (failed != (fitness == FAILED_FITNESS)) {
            throw new IllegalArgumentException("a score is failed exactly when its fitness is " + FAILED_FITNESS);
        }
    }

    /** The score of an animal that completed its life span. */
    public static Score of(double fitness) {
        return new Score(fitness, false);
    }

    /** The score of a broken simulation. */
    public static Score failure() {
        return new Score(FAILED_FITNESS, true);
    }

    /** The score a recorded fitness stands for: {@link #FAILED_FITNESS} reads back as failed. */
    public static Score fromRecorded(double fitness) {
        return fitness == FAILED_FITNESS ? failure() : of(fitness);
    }
}
