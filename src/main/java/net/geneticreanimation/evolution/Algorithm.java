package net.geneticreanimation.evolution;

/**
 * The search that breeds each generation, by the name the {@code algorithm} setting uses.
 * {@link #GA} is the original's genetic algorithm; the others are built outside this package
 * (the search package), from these names. Immutable.
 */
public enum Algorithm {
    GA("ga", "the original's genetic algorithm, with the selection, crossover and mutation settings"),
    CMA_ES("cma-es", "the covariance matrix adaptation evolution strategy, population as its lambda, from the"
            + " mean 0 with step cma-es-sigma; no elite"),
    NOVELTY("novelty", "novelty search: the GA's operators selecting by novelty, the mean distance of a life's"
            + " descriptors to its novelty-k nearest in the archive and the generation; no elite"),
    MAP_ELITES("map-elites", "MAP-Elites: an elite per cell of a grid of map-resolution cells per descriptor;"
            + " each child mutates a random elite (map-crossover: crosses two first)");

    /** Whether it breeds by behaviour, so that its lives are described. */
    public boolean byBehaviour() {
        return this == NOVELTY || this == MAP_ELITES;
    }

    private final String key;
    private final String description;

    Algorithm(String key, String description) {
        this.key = key;
        this.description = description;
    }

    /** The name the {@code algorithm} setting uses. */
    public String key() {
        return key;
    }

    /** What it is, in a few words, for help texts. */
    public String description() {
        return description;
    }
}
