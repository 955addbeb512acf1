package net.geneticreanimation.evolution;

import java.util.List;

/**
 * Minimum, mean and maximum fitness of one generation over the creatures whose simulation
 * completed, and how many failed. When every creature failed, all three are
 * {@link Score#FAILED_FITNESS}. Immutable.
 */
public record FitnessStats(double min, double mean, double max, int failed, int size) {
    public static FitnessStats of(List<Individual> individuals) {
        double min = Double.POSITIVE_INFINITY;
        double max = Double.NEGATIVE_INFINITY;
        double sum = 0;
        int completed = 0;
        for (Individual individual : individuals) {
            if (individual.score().failed()) {
                continue;
            }
            double f = individual.fitness();
            min = Math.min(min, f);
            max = Math.max(max, f);
            sum += f;
            completed++;
        }
        if (completed == 0) {
            double f = Score.FAILED_FITNESS;
            return new FitnessStats(f, f, f, individuals.size(), individuals.size());
        }
        return new FitnessStats(min, sum / completed, max, individuals.size() - completed, individuals.size());
    }
}
