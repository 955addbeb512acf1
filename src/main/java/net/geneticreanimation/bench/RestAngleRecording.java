package net.geneticreanimation.bench;

import java.util.Arrays;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.Trial;

/**
 * The rest angles the effector set for every joint after each of a full trial's {@code steps}
 * steps, the original worm's {@code OpenLoopReplay.JOINTS} per step, and the score the trial ended with: what
 * {@link OpenLoopReplay} feeds back to the joint drives. Immutable: the angles are copied in and
 * never handed out.
 */
public record RestAngleRecording(Genome genome, int steps, double[] restAngles, Score score) {
    public RestAngleRecording {
        if (steps < 0 || restAngles.length < steps * OpenLoopReplay.JOINTS) {
            throw new IllegalArgumentException(steps + " steps need " + steps * OpenLoopReplay.JOINTS
                    + " rest angles, got " + restAngles.length);
        }
        restAngles = Arrays.copyOf(restAngles, steps * OpenLoopReplay.JOINTS);
    }

    /** Rest angle number {@code index}: step {@code index / JOINTS}, joint {@code index % JOINTS}. */
    public double restAngle(int index) {
        return restAngles[index];
    }

    @Override
    public double[] restAngles() {
        return restAngles.clone();
    }
}
