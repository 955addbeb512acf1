package net.geneticreanimation.render;

import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Individual;

/**
 * How a generation's fitness is spread: its 10th, 25th, 50th (median), 75th and 90th
 * percentiles over the animals whose simulation completed, each interpolated linearly between
 * the two nearest ranks (as R's default, type 7, does). Immutable.
 */
public record FitnessBands(double p10, double p25, double p50, double p75, double p90) {
    /** The bands of {@code individuals}; empty if every simulation failed. */
    public static Optional<FitnessBands> of(List<Individual> individuals) {
        double[] fitness = individuals.stream().filter(i -> !i.score().failed()).mapToDouble(Individual::fitness)
                .sorted().toArray();
        if (fitness.length == 0) {
            return Optional.empty();
        }
        return Optional.of(new FitnessBands(percentile(fitness, 0.10), percentile(fitness, 0.25),
                percentile(fitness, 0.50), percentile(fitness, 0.75), percentile(fitness, 0.90)));
    }

    /** The {@code p}-quantile of the ascending {@code sorted}. */
    static double percentile(double[] sorted, double p) {
        double rank = (sorted.length - 1) * p;
        int below = (int) Math.floor(rank);
        int above = Math.min(below + 1, sorted.length - 1);
        return sorted[below] + (rank - below) * (sorted[above] - sorted[below]);
    }
}
