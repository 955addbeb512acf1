package net.geneticreanimation.bench;

import java.util.Arrays;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.Trial;

/**
 * The commands the effector set for every brain output after each of a full trial's
 * {@code steps} steps, {@code outputs} per step (the original worm's 4 rest angles, or its
 * muscles' 8 rest lengths), and the score the trial ended with: what {@link OpenLoopReplay}
 * feeds back to the joint drives, and the touching contacts summed over the steps. Immutable: the commands are copied in and never handed out.
 */
public record RestAngleRecording(Genome genome, int steps, int outputs, double[] restAngles, Score score,
                                 long contacts) {
    public RestAngleRecording {
        if (steps < 0 || outputs < 1 || restAngles.length < steps * outputs) {
            throw new IllegalArgumentException(steps + " steps of " + outputs + " outputs need " + steps * outputs
                    + " commands, got " + restAngles.length);
        }
        restAngles = Arrays.copyOf(restAngles, steps * outputs);
    }

    /** Command number {@code index}: step {@code index / outputs}, output {@code index % outputs}. */
    public double restAngle(int index) {
        return restAngles[index];
    }

    @Override
    public double[] restAngles() {
        return restAngles.clone();
    }
}
