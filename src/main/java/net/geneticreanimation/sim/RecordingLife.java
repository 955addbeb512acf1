package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentMap;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;

/**
 * A {@link Life} that keeps the lives it simulates, while told to, as {@link ReplayTrack}s, so
 * a viewer can show the newest generation, every animal of it, without simulating it again. The score is the
 * track's, which is {@link net.geneticreanimation.sim.Trial}'s (the track runs one), so keeping
 * changes no result.
 *
 * <p>Evaluator threads call {@link #live} at once; the thread that runs the evaluations calls
 * {@link #take} between two of them. Thread-safe in that sense.
 */
public final class RecordingLife implements Life {
    /** At most this many bytes of tracks per generation are kept; beyond, {@link #worthIt} says no. */
    public static final long MAX_BYTES_PER_GENERATION = 64L << 20;

    private final PhysicsSettings physics;
    private final Blueprint blueprint;
    private final int lifespan;
    /** The life while nothing is kept: scores only. */
    private final Life plain;
    /** Keyed by genome: two individuals with the same genes live the same life. Never iterated for results. */
    private final ConcurrentMap<Genome, ReplayTrack> kept = new ConcurrentHashMap<>();
    /**
     * Whether lives are kept now. Keeping costs the evaluation threads time (measured in
     * docs/history/performance.md), so a viewer keeps them only when it will soon show them.
     */
    private volatile boolean keeping = true;

    public RecordingLife(PhysicsSettings physics, Blueprint blueprint, int lifespan) {
        ReplayTrack.requireHolds(lifespan);
        this.physics = physics;
        this.blueprint = blueprint;
        this.lifespan = lifespan;
        this.plain = Life.of(physics, blueprint, lifespan);
    }

    /**
     * Whether keeping a whole generation of {@code population} such lives fits in
     * {@link #MAX_BYTES_PER_GENERATION} (and a replay can show them at all).
     */
    public static boolean worthIt(Blueprint blueprint, int lifespan, int population) {
        return ReplayTrack.holds(lifespan)
                && ReplayTrack.bytesFor(blueprint, lifespan) * population <= MAX_BYTES_PER_GENERATION;
    }

    /** Keeps the lives simulated from now on, or ({@code false}) only scores them, as the plain life does. */
    public void keep(boolean on) {
        keeping = on;
    }

    @Override
    public Score live(Genome genome) throws InterruptedException {
        if (!keeping) {
            return plain.live(genome);
        }
        ReplayTrack track = new ReplayTrack("", genome, physics, blueprint, lifespan, Double.NaN);
        track.simulate();
        kept.put(genome, track);
        return track.finalScore();
    }

    /**
     * The kept lives of {@code generation}'s individuals, in its order, without a caption (see
     * {@link ReplayTrack#as}) and recorded with each individual's fitness; null for an individual
     * whose life was not kept (an elite carried from a generation before the first kept one).
     * Lives of genomes not in {@code generation} are let go; those in it are kept for the next
     * generation's elites. Call between two evaluations.
     */
    public List<ReplayTrack> take(Generation generation) {
        List<Individual> individuals = generation.individuals();
        List<ReplayTrack> tracks = new ArrayList<>(individuals.size());
        // Only asked what it holds; linked, as everything in the simulation core, so no order is left to hashing.
        Set<Genome> present = new LinkedHashSet<>();
        for (int i = 0; i < individuals.size(); i++) {
            Individual individual = individuals.get(i);
            present.add(individual.genome());
            ReplayTrack track = kept.get(individual.genome());
            tracks.add(track == null ? null : track.as("", individual.fitness()));
        }
        kept.keySet().retainAll(present);
        return tracks;
    }
}
