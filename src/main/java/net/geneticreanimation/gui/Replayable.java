package net.geneticreanimation.gui;

import java.util.Objects;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * A genome the viewer can replay, with the settings it was evaluated under and the fitness it
 * was recorded with. Immutable.
 *
 * @param caption         shown in the view, e.g. "seed4: generation 3, best"
 * @param run             the run whose generation it comes from, or null (e.g. from a file)
 * @param generation      its generation in that run, or -1
 * @param recordedFitness NaN if none is recorded
 */
record Replayable(String caption, RunIdentity run, int generation, Genome genome, double recordedFitness,
                  RunConfig config) {
    Replayable {
        Objects.requireNonNull(genome, "genome");
        Objects.requireNonNull(config, "config");
        if ((run == null) != (generation < 0)) {
            throw new IllegalArgumentException("a generation belongs to a run: run " + run + ", generation " + generation);
        }
    }

    /** A genome from a file, captioned with its folder, file name and index, e.g. "tumbler/best.txt #0". */
    /** The brain's weights of the genome: all of it, or its first genes when the run evolves bodies. */
    Genome brainWeights() {
        return net.geneticreanimation.sim.ReplayTrack.brainWeights(genome, config.blueprint());
    }

    static Replayable of(SavedGenome saved) {
        return new Replayable(saved.caption(), null, -1, saved.genome(), saved.recordedFitness(),
                saved.config());
    }

    /** The best of {@code generation} of the run {@code run}, captioned with the run's name. */
    static Replayable best(Generation generation, RunIdentity run, RunConfig config) {
        return of(generation.best(), "generation " + generation.number() + ", best", run, generation.number(), config);
    }

    /**
     * Individual {@code index} of {@code generation} (its position in the generation's file),
     * captioned with its rank: "generation 3, rank 2 of 10 (#7)", or "best" for the best.
     */
    static Replayable individual(Generation generation, int index, RunIdentity run, RunConfig config) {
        if (index == generation.bestIndex()) {
            return best(generation, run, config);
        }
        return of(generation.individuals().get(index), "generation " + generation.number() + ", rank "
                + (PopulationRanks.of(generation).rankOf(index) + 1) + " of " + generation.individuals().size() + " (#"
                + index + ")", run, generation.number(), config);
    }

    /** {@code individual} of {@code run}'s generation {@code number}, captioned "RUN: what". */
    static Replayable of(Individual individual, String what, RunIdentity run, int number, RunConfig config) {
        String caption = run.name().isEmpty() ? what : run.name() + ": " + what;
        return new Replayable(caption, run, number, individual.genome(), individual.fitness(),
                config.inGeneration(number));
    }

    /** Whether its life span fits a {@link ReplayTrack}. */
    boolean canReplay() {
        return ReplayTrack.holds(config.lifespan());
    }

    /** A new track, to be simulated. */
    ReplayTrack track() {
        return new ReplayTrack(caption, genome, config.physics(), config.blueprint(), config.lifespan(), recordedFitness);
    }
}
