package net.geneticreanimation.gui;

import java.util.Objects;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.render.ReplayTrack;

/**
 * A genome the viewer can replay, with the settings it was evaluated under and the fitness it
 * was recorded with. Immutable.
 *
 * @param caption         shown in the view, e.g. "generation 3, best"
 * @param generation      the generation of the run shown it comes from, or -1 (e.g. from a file)
 * @param recordedFitness NaN if none is recorded
 */
record Replayable(String caption, int generation, Genome genome, double recordedFitness, RunConfig config) {
    Replayable {
        Objects.requireNonNull(genome, "genome");
        Objects.requireNonNull(config, "config");
    }

    /** A genome from a file, captioned with its folder, file name and index, e.g. "tumbler/best.txt #0". */
    static Replayable of(SavedGenome saved) {
        return new Replayable(ReplayTrack.captionOf(saved), -1, saved.genome(), saved.recordedFitness(), saved.config());
    }

    /** Whether its life span fits a {@link ReplayTrack}. */
    boolean replayable() {
        return config.lifespan() <= ReplayTrack.MAX_STEPS;
    }

    /** A new track, to be simulated. */
    ReplayTrack track() {
        return new ReplayTrack(caption, genome, config.physics(), config.blueprint(), config.lifespan(), recordedFitness);
    }
}
