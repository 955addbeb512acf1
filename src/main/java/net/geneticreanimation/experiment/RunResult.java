package net.geneticreanimation.experiment;

import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.StatsFile;

/**
 * A finished run of an experiment: its statistics per generation and the gait of its final
 * best animal. Immutable.
 *
 * @param gait the gait of the last generation's best, replayed ({@code sim.Gait} names, or "failed")
 * @param body the body of the last generation's best: its own, when the run evolves bodies
 */
public record RunResult(Experiment.Task task, List<StatsFile.Row> rows, String gait, BodyDefinition body) {
    public RunResult {
        rows = List.copyOf(rows);
        if (rows.isEmpty()) {
            throw new IllegalArgumentException(task + " has no generation");
        }
    }

    /** The best fitness of generation {@code number}. */
    public double best(int number) {
        return rows.get(number).max();
    }

    /** The best fitness of the last generation. */
    public double finalBest() {
        return rows.get(rows.size() - 1).max();
    }

    public double finalMean() {
        return rows.get(rows.size() - 1).mean();
    }

    /** How many animals failed (broke the simulation) over the whole run (the CSV's {@code failed_worms}). */
    public int failedWorms() {
        return rows.stream().mapToInt(StatsFile.Row::failed).sum();
    }
}
