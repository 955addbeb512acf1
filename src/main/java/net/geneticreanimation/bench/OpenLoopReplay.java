package net.geneticreanimation.bench;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Animal;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.Arena;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;

/**
 * The physics of the original worm's life without its brain: a fresh arena and worm whose joint
 * drives are fed, open-loop, the rest angles that a full {@link Trial} of the same genome set at each step.
 * Since a fresh world is deterministic, this is the same trajectory bit for bit, so the physics
 * work (the joint drives' own few operations included) is identical and the time it takes is the
 * floor under an evaluation: the difference is what sensing, thinking and checking cost. Used by
 * benchmarks only.
 *
 * <p>Not thread-safe: one thread steps it. Nothing is allocated per step.
 */
public final class OpenLoopReplay {
    /** Benchmarks measure the original worm, with the joint's outputs per gap. */
    static Blueprint blueprint(PhysicsSettings settings) {
        return Blueprint.ORIGINAL.forJoint(settings.joint());
    }

    private final Arena arena;
    private final Animal worm;
    private final RestAngleRecording recording;
    private int steps;

    /** A fresh arena and worm, ready to replay {@code recording} from its first step. */
    public OpenLoopReplay(RestAngleRecording recording, PhysicsSettings settings) {
        this.recording = recording;
        this.arena = new Arena(settings);
        // Built by a Trial, brain and all, though only the worm is driven: so the floor's set-up
        // allocates what an evaluation's does, and the two differ by per-step work alone.
        new Trial(recording.genome(), arena, blueprint(settings));
        this.worm = arena.animal();
    }

    /**
     * Runs a full trial of {@code genome} and records the rest angles it set after each step.
     * The recording ends where the trial ended: after {@code lifespan} steps, or earlier if
     * the simulation broke.
     */
    public static RestAngleRecording record(Genome genome, PhysicsSettings settings, int lifespan) {
        Arena arena = new Arena(settings);
        Trial trial = new Trial(genome, arena, blueprint(settings));
        Animal worm = arena.animal();
        int outputs = worm.outputs();
        double[] commands = new double[lifespan * outputs];
        while (trial.steps() < lifespan && trial.advance(1) == 1) {
            int offset = (trial.steps() - 1) * outputs;
            for (int output = 0; output < outputs; output++) {
                commands[offset + output] = worm.command(output);
            }
        }
        return new RestAngleRecording(genome, trial.steps(), outputs, commands, trial.score());
    }

    /**
     * Advances up to {@code count} recorded steps: one physics step, then the joints driven
     * towards the rest angles the creature set after that step in the full trial.
     *
     * @return the number of steps taken, fewer than {@code count} at the end of the recording
     */
    public int advance(int count) {
        int taken = 0;
        while (taken < count && steps < recording.steps()) {
            arena.step();
            int outputs = recording.outputs();
            int offset = steps * outputs;
            for (int output = 0; output < outputs; output++) {
                worm.holdCommand(output, recording.restAngle(offset + output));
            }
            steps++;
            taken++;
        }
        return taken;
    }

    /** Steps taken so far. */
    public int steps() {
        return steps;
    }

    /** Whether every recorded step has been replayed. */
    public boolean finished() {
        return steps == recording.steps();
    }

    /** Where every segment is now. */
    public Pose pose() {
        return worm.pose();
    }

    /** The score the recorded trial ended with. */
    public Score recordedScore() {
        return recording.score();
    }
}
