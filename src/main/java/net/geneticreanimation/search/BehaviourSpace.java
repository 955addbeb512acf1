package net.geneticreanimation.search;

import java.util.List;

/**
 * What the searches that breed by behaviour know of it: the descriptors' names and ranges, and
 * their parameters. Immutable: arrays are copied in and out.
 *
 * @param keys             the descriptors' names, in order
 * @param noveltyK         novelty's nearest neighbours
 * @param noveltyThreshold the novelty above which a behaviour enters the archive, range-scaled units
 * @param mapResolution    MAP-Elites' cells per descriptor
 * @param mapCrossover     whether MAP-Elites crosses two elites before mutating
 * @param qdShift          what the QD-score adds to each elite's fitness, so that every term is positive
 */
public record BehaviourSpace(List<String> keys, double[] low, double[] high, int noveltyK, double noveltyThreshold,
                             int mapResolution, boolean mapCrossover, double qdShift) {
    public BehaviourSpace {
        keys = List.copyOf(keys);
        low = low.clone();
        high = high.clone();
        if (keys.isEmpty() || low.length != keys.size() || high.length != keys.size()) {
            throw new IllegalArgumentException("a behaviour space needs a low and a high for each of its descriptors");
        }
        for (int d = 0; d < low.length; d++) {
            if (!(low[d] < high[d])) {
                throw new IllegalArgumentException("descriptor " + keys.get(d) + "'s low must be below its high");
            }
        }
    }

    @Override
    public double[] low() {
        return low.clone();
    }

    @Override
    public double[] high() {
        return high.clone();
    }

    /** The empty map of this space. */
    EliteMap emptyMap() {
        int[] resolution = new int[keys.size()];
        java.util.Arrays.fill(resolution, mapResolution);
        return new EliteMap(keys, resolution, low, high, qdShift);
    }

    /** The distance of two behaviours, each descriptor scaled by its range. */
    double distance(double[] a, double[] b) {
        double sum = 0;
        for (int d = 0; d < a.length; d++) {
            double step = (a[d] - b[d]) / (high[d] - low[d]);
            sum += step * step;
        }
        return Math.sqrt(sum);
    }
}
