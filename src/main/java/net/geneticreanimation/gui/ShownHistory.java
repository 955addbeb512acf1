package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.RecordingLife;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The finished generations of the run shown, each stored once, oldest first; its best so far
 * (the first generation to reach the top fitness); and the newest generation's lives as the
 * running evolution simulated them, kept so that they replay without being simulated again.
 * Confined to the thread of its {@link RunSession}.
 */
final class ShownHistory {
    private final List<Generation> generations = new ArrayList<>();
    private Individual bestSoFar;
    private int bestSoFarGeneration;
    /** The newest generation's lives as the run simulated them, by individual (null where not kept). */
    private List<ReplayTrack> newestLives = List.of();
    private int newestLivesGeneration = -1;
    /** The running evolution's lives, kept only when the replay will soon want them; null if none. */
    private RecordingLife keptLives;

    /** Forgets everything: another run is shown. */
    void clear() {
        generations.clear();
        bestSoFar = null;
        newestLives = List.of();
        newestLivesGeneration = -1;
        keptLives = null;
    }

    /**
     * A life that keeps a generation's animals as they are evaluated, so the newest generation
     * replays without being simulated again; null if a generation of them would take too much
     * memory. It keeps them only when told ({@link #keepLives(boolean)}).
     */
    RecordingLife recordingFor(RunConfig config) {
        // A terrain drawn anew each generation is not the config's: those lives are simulated again when shown.
        keptLives = !config.variesByGeneration()
                && RecordingLife.worthIt(config.blueprint(), config.lifespan(), config.ga().populationSize())
                ? new RecordingLife(config.physics(), config.blueprint(), config.lifespan())
                : null;
        return keptLives;
    }

    /** Whether the running evolution keeps its animals' lives from now on (see {@link LifeKeeping}). */
    void keepLives(boolean keep) {
        if (keptLives != null) {
            keptLives.keep(keep);
        }
    }

    /** Adds a finished generation and keeps the best so far: the first to reach the top fitness. */
    void remember(Generation generation) {
        generations.add(generation);
        Individual best = generation.best();
        if (bestSoFar == null || best.fitness() > bestSoFar.fitness()) {
            bestSoFar = best;
            bestSoFarGeneration = generation.number();
        }
    }

    /** Keeps {@code lives}, generation {@code number}'s as the run simulated them (by individual). */
    void keepLives(int number, List<ReplayTrack> lives) {
        newestLives = lives;
        newestLivesGeneration = number;
    }

    /** Oldest first; unmodifiable, and live. */
    List<Generation> generations() {
        return Collections.unmodifiableList(generations);
    }

    Optional<Generation> generation(int number) {
        int index = indexOf(number);
        return index < 0 ? Optional.empty() : Optional.of(generations.get(index));
    }

    /** The position of generation {@code number} in {@link #generations()}, or -1. */
    int indexOf(int number) {
        if (!generations.isEmpty()) {
            int index = number - generations.get(0).number();
            if (index >= 0 && index < generations.size() && generations.get(index).number() == number) {
                return index;
            }
        }
        return -1;
    }

    Optional<Generation> newest() {
        return generations.isEmpty() ? Optional.empty() : Optional.of(generations.get(generations.size() - 1));
    }

    /** The fittest genome so far; null before the first generation. */
    Individual bestSoFar() {
        return bestSoFar;
    }

    int bestSoFarGeneration() {
        return bestSoFarGeneration;
    }

    StatusLine.Best best() {
        return bestSoFar == null ? null : new StatusLine.Best(bestSoFar.fitness(), bestSoFarGeneration);
    }

    /** The life of {@code genome} in generation {@code number} as the run simulated it, or null. */
    ReplayTrack keptLife(int number, Genome genome) {
        if (number != newestLivesGeneration) {
            return null;
        }
        for (ReplayTrack kept : newestLives) {
            if (kept != null && kept.genome().equals(genome)) {
                return kept;
            }
        }
        return null;
    }

    /** Individual {@code index}'s life in generation {@code number} as the run simulated it, or null. */
    ReplayTrack keptLife(int number, int index) {
        return number == newestLivesGeneration && index < newestLives.size() ? newestLives.get(index) : null;
    }
}
