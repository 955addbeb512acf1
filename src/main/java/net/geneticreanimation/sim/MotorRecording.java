package net.geneticreanimation.sim;

import java.util.Arrays;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * The motor speeds a full trial of {@code genome} set after each of its {@code steps} steps,
 * the original worm's {@code OpenLoopReplay.JOINTS} per step, and the score it ended with: what {@link OpenLoopReplay}
 * feeds back. Immutable: the speeds are copied in and never handed out.
 */
public record MotorRecording(Genome genome, int steps, float[] motorSpeeds, Score score) {
    public MotorRecording {
        if (steps < 0 || motorSpeeds.length < steps * OpenLoopReplay.JOINTS) {
            throw new IllegalArgumentException(steps + " steps need " + steps * OpenLoopReplay.JOINTS
                    + " motor speeds, got " + motorSpeeds.length);
        }
        motorSpeeds = Arrays.copyOf(motorSpeeds, steps * OpenLoopReplay.JOINTS);
    }

    /** Motor speed number {@code index}: step {@code index / JOINTS}, joint {@code index % JOINTS}. */
    public float speed(int index) {
        return motorSpeeds[index];
    }

    @Override
    public float[] motorSpeeds() {
        return motorSpeeds.clone();
    }
}
