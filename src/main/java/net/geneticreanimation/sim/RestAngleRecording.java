package net.geneticreanimation.sim;

import java.util.Arrays;
import net.geneticreanimation.creature.Worm;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * The rest angles the effector set for every joint after each of a full trial's {@code steps}
 * steps, {@link Worm#JOINTS} per step, and the score the trial ended with: what
 * {@link OpenLoopReplay} feeds back to the joint drives. Immutable: the angles are copied in and
 * never handed out.
 */
public record RestAngleRecording(Genome genome, int steps, double[] restAngles, Score score) {
    public RestAngleRecording {
        if (steps < 0 || restAngles.length < steps * Worm.JOINTS) {
            throw new IllegalArgumentException(steps + " steps need " + steps * Worm.JOINTS
                    + " rest angles, got " + restAngles.length);
        }
        restAngles = Arrays.copyOf(restAngles, steps * Worm.JOINTS);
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
