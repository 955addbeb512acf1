package net.geneticreanimation.experiment;

import java.util.List;

/**
 * The finished runs of one arm, and what the report says of them. Immutable.
 *
 * @param expected how many runs the arm has in all, finished or not
 */
public record ArmResult(Arm arm, List<RunResult> runs, int expected) {
    public ArmResult {
        runs = List.copyOf(runs);
    }

    /** Each finished run's final best fitness, in seed order. */
    public double[] finalBests() {
        return runs.stream().mapToDouble(RunResult::finalBest).toArray();
    }

    /** Each finished run's best fitness of generation {@code number}. */
    public double[] bests(int number) {
        return runs.stream().mapToDouble(r -> r.best(number)).toArray();
    }

    /** The share of finished runs in which at least one animal broke the simulation; NaN with none finished. */
    public double failedShare() {
        return runs.isEmpty() ? Double.NaN : (double) runs.stream().filter(r -> r.failedWorms() > 0).count() / runs.size();
    }

    /** How many final bests have gait {@code name}. */
    public int gaitCount(String name) {
        return (int) runs.stream().filter(r -> r.gait().equals(name)).count();
    }
}
