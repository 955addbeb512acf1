package net.geneticreanimation.sim;

import java.util.List;

/**
 * The settings of the searches that breed by behaviour (algorithm novelty and map-elites): the
 * behaviour descriptors and each search's parameters. Immutable; validated.
 *
 * @param descriptors       what a life's behaviour is, in order (at least one)
 * @param noveltyK          novelty search's neighbours: a behaviour's novelty is its mean distance to the k nearest
 * @param noveltyThreshold  the novelty above which a behaviour enters the novelty archive, in range-scaled units
 * @param mapResolution     MAP-Elites' cells per descriptor
 * @param mapCrossover      whether MAP-Elites crosses two elites before mutating (else it mutates one)
 */
public record BehaviourSearch(List<Descriptor> descriptors, int noveltyK, double noveltyThreshold, int mapResolution,
                              boolean mapCrossover) {
    public static final int DEFAULT_NOVELTY_K = 15;
    public static final double DEFAULT_NOVELTY_THRESHOLD = 0.05;
    public static final int DEFAULT_MAP_RESOLUTION = 10;
    public static final int MAX_NOVELTY_K = 10_000;
    public static final int MAX_MAP_RESOLUTION = 1000;
    /** The largest novelty threshold: above the largest distance of behaviours in range, √13. */
    public static final double MAX_NOVELTY_THRESHOLD = 10;
    /** The default descriptors: what every body has. */
    public static final List<Descriptor> DEFAULT_DESCRIPTORS = List.of(Descriptor.ofKey("airborne").orElseThrow(),
            Descriptor.ofKey("turns").orElseThrow());
    /** The defaults. */
    public static final BehaviourSearch DEFAULT = new BehaviourSearch(DEFAULT_DESCRIPTORS, DEFAULT_NOVELTY_K,
            DEFAULT_NOVELTY_THRESHOLD, DEFAULT_MAP_RESOLUTION, false);

    public BehaviourSearch {
        descriptors = List.copyOf(descriptors);
        if (descriptors.isEmpty() || descriptors.stream().distinct().count() != descriptors.size()) {
            throw new IllegalArgumentException("descriptors must name at least one descriptor, each once");
        }
        if (noveltyK < 1 || noveltyK > MAX_NOVELTY_K) {
            throw new IllegalArgumentException("novelty-k must be in 1.." + MAX_NOVELTY_K + ", was " + noveltyK);
        }
        if (!(noveltyThreshold >= 0 && noveltyThreshold <= MAX_NOVELTY_THRESHOLD)) {
            throw new IllegalArgumentException("novelty-threshold must be in [0, " + MAX_NOVELTY_THRESHOLD + "], was "
                    + noveltyThreshold);
        }
        if (mapResolution < 1 || mapResolution > MAX_MAP_RESOLUTION) {
            throw new IllegalArgumentException("map-resolution must be in 1.." + MAX_MAP_RESOLUTION + ", was "
                    + mapResolution);
        }
    }

    /** The descriptors' keys, in order. */
    public List<String> keys() {
        return descriptors.stream().map(Descriptor::key).toList();
    }

    /** Each descriptor's range's low end, in order. */
    public double[] low() {
        return descriptors.stream().mapToDouble(Descriptor::low).toArray();
    }

    /** Each descriptor's range's high end, in order. */
    public double[] high() {
        return descriptors.stream().mapToDouble(Descriptor::high).toArray();
    }
}
