package net.geneticreanimation.bench;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Animal;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.Arena;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;
import org.jbox2d.dynamics.contacts.Contact;

/**
 * The physics of an animal's life without its brain: a fresh arena and animal whose joint
 * drives are fed, open-loop, the rest angles that a full {@link Trial} of the same genome set at each step.
 * Since a fresh world is deterministic, this is the same trajectory bit for bit, so the physics
 * work (the joint drives' own few operations included) is identical and the time it takes is the
 * floor under an evaluation: the difference is what sensing, thinking and checking cost. Used by
 * benchmarks only.
 *
 * <p>Not thread-safe: one thread steps it. Nothing is allocated per step.
 */
public final class OpenLoopReplay {
    /** The original worm with the settings' joint: what benchmarks measure unless given a body. */
    public static Blueprint blueprint(PhysicsSettings settings) {
        return Blueprint.ORIGINAL.forJoint(settings.joint());
    }

    private final Arena arena;
    private final Animal animal;
    private final RestAngleRecording recording;
    private int steps;

    /** A fresh arena and original worm, ready to replay {@code recording} from its first step. */
    public OpenLoopReplay(RestAngleRecording recording, PhysicsSettings settings) {
        this(recording, settings, blueprint(settings));
    }

    /** A fresh arena and animal of {@code blueprint}, ready to replay {@code recording} from its first step. */
    public OpenLoopReplay(RestAngleRecording recording, PhysicsSettings settings, Blueprint blueprint) {
        this.recording = recording;
        this.arena = new Arena(settings);
        // Built by a Trial, brain and all, though only the animal is driven: so the floor's set-up
        // allocates what an evaluation's does, and the two differ by per-step work alone.
        new Trial(recording.genome(), arena, blueprint);
        this.animal = arena.animal();
    }

    /**
     * Runs a full trial of {@code genome} and records the rest angles it set after each step.
     * The recording ends where the trial ended: after {@code lifespan} steps, or earlier if
     * the simulation broke.
     */
    public static RestAngleRecording record(Genome genome, PhysicsSettings settings, int lifespan) {
        return record(genome, settings, blueprint(settings), lifespan);
    }

    /**
     * The same for an animal of {@code blueprint}; the recording also counts the touching
     * contacts after each step (parts on the ground, on the wall and on each other), which
     * the contact solver's work grows with.
     */
    public static RestAngleRecording record(Genome genome, PhysicsSettings settings, Blueprint blueprint,
                                            int lifespan) {
        Arena arena = new Arena(settings);
        Trial trial = new Trial(genome, arena, blueprint);
        Animal animal = arena.animal();
        int outputs = animal.outputs();
        double[] commands = new double[lifespan * outputs];
        long contacts = 0;
        while (trial.steps() < lifespan && trial.advance(1) == 1) {
            int offset = (trial.steps() - 1) * outputs;
            for (int output = 0; output < outputs; output++) {
                commands[offset + output] = animal.command(output);
            }
            contacts += touchingContacts(arena);
        }
        return new RestAngleRecording(genome, trial.steps(), outputs, commands, trial.score(), contacts);
    }

    private static int touchingContacts(Arena arena) {
        int touching = 0;
        for (Contact contact = arena.world().getContactList(); contact != null; contact = contact.getNext()) {
            if (contact.isTouching()) {
                touching++;
            }
        }
        return touching;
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
                animal.holdCommand(output, recording.restAngle(offset + output));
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

    /** Where every part is now. */
    public Pose pose() {
        return animal.pose();
    }

    /** The score the recorded trial ended with. */
    public Score recordedScore() {
        return recording.score();
    }
}
