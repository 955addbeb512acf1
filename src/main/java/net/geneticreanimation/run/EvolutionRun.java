package net.geneticreanimation.run;

import java.io.IOException;
import java.nio.channels.ClosedByInterruptException;
import java.nio.file.Files;
import java.util.List;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.sim.Life;
import net.geneticreanimation.evolution.Breeder;
import net.geneticreanimation.search.Archives;
import net.geneticreanimation.search.BehaviourSpace;
import net.geneticreanimation.search.Breeders;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.search.MapElitesBreeder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.sim.BehaviourSearch;
import net.geneticreanimation.sim.DescribedLife;
import net.geneticreanimation.sim.Trial;
import net.geneticreanimation.sim.ParallelEvaluator;

/**
 * One evolution run from its {@link RunStart} to its end, writing its {@link RunFolder} as it
 * goes: the single driver behind {@code evolve}, {@code experiment} and the GUI, so their folders
 * are interchangeable.
 *
 * <p>Runs on the calling thread and evaluates on {@code threads} worker threads. Interrupt the
 * calling thread to stop: the generation in progress is abandoned and every finished one is
 * already on disk; a run from a {@link RunStart#saved saved start} continues it later, with the
 * same result as if it had never stopped. While it runs, it holds a {@link RunClaim} on the
 * folder, so no other run writes it at the same time. Not thread-safe; the observer is called
 * from the calling thread, except {@link Observer#evaluated}, which comes from worker threads.
 */
public final class EvolutionRun {
    private final RunStart start;
    private final RunConfig config;
    private final RunFolder folder;
    private final int threads;
    private final Life life;
    /** The breeder of the evolution running, for a MAP-Elites map's figures in {@code stats.csv}. */
    private Breeder breeder;

    public EvolutionRun(RunStart start, int threads) {
        this(start, threads, Life.of(start.config().physics(), start.config().blueprint(), start.config().lifespan()));
    }

    /**
     * A run whose animals are simulated by {@code life}, which must be the start's config's life (it
     * may keep what it sees, as the window does to show the newest generation).
     */
    public EvolutionRun(RunStart start, int threads, Life life) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + threads);
        }
        this.start = start;
        this.config = start.config();
        this.folder = start.folder();
        this.threads = threads;
        this.life = life;
    }

    /** The evaluator of a run of {@code config} whose life is {@code life} while the world stays the same. */
    static ParallelEvaluator evaluator(RunConfig config, Life life, int threads) {
        if (config.ga().algorithm().byBehaviour()) {
            // Every life described: the window's own life (which keeps poses) is not used for these searches.
            return ParallelEvaluator.describing(generation -> new DescribedLife(config.inGeneration(generation).physics(),
                    config.blueprint(), config.lifespan(), config.behaviour().descriptors()),
                    config.variesByGeneration(), threads);
        }
        if (!config.variesByGeneration()) {
            return new ParallelEvaluator(life, threads);
        }
        return new ParallelEvaluator(generation -> Life.of(config.inGeneration(generation).physics(),
                config.blueprint(), config.lifespan()), true, threads);
    }

    /** Hears of a run's progress. */
    public interface Observer {
        /** Generation {@code number} starts; {@code evaluations} animals are to be simulated. */
        default void generationStarted(int number, int evaluations) {
        }

        /** {@code done} animals of the current generation are evaluated; called from worker threads. */
        default void evaluated(int done) {
        }

        /**
         * Generation {@code generation} is evaluated and its files are written next: a file this
         * adds to the folder (a GIF of the best) is on disk before {@code stats.csv} marks the
         * generation complete, so a stop at any moment leaves every complete generation with it.
         * Called on the calling thread; throwing stops the run before the generation is recorded.
         */
        default void generationEvaluated(Generation generation) throws IOException, InterruptedException {
        }

        /** Generation {@code generation} is evaluated and written to the folder. */
        default void generationDone(Generation generation) {
        }
    }

    /**
     * Evolves from the start until the configured number of generations is done. A fresh start
     * is evaluated as generation 0. A saved one is checked first (its last complete generation
     * simulated and bred again must give what its files hold), then what a cut-short generation
     * left is removed, and the run goes on from the last complete generation (or evaluates
     * generation 0 again if none is complete); the folder ends up byte for byte as if the run had
     * never stopped.
     *
     * @return the last generation
     * @throws InputFileException if a saved run's files do not hold what the run made
     */
    public Generation evolve(Observer observer) throws IOException, InterruptedException, InputFileException {
        try {
            if (start instanceof RunStart.Saved saved) {
                return evolveSaved(saved.point(), observer);
            }
            return evolveFresh(((RunStart.Fresh) start).population().orElse(null), observer);
        } catch (FolderStates.Unreadable e) {
            throw e.problem();
        } catch (Archives.Unreadable e) {
            throw new InputFileException(e.file(), e.line(), e.problem());
        } catch (java.io.UncheckedIOException e) {
            throw e.getCause();
        }
    }

    @SuppressWarnings("try") // the claim is held for its scope, never named in it
    private Generation evolveFresh(List<Genome> population, Observer observer)
            throws IOException, InterruptedException {
        try (RunClaim claim = folder.claim();
             ParallelEvaluator evaluator = evaluator(config, life, threads)) {
            if (Files.exists(folder.directory().resolve(RunFolder.STATS))) {
                // A folder not claimed since its creation, resumed by another process meanwhile:
                // starting again would undo that process's work.
                throw new RunClaim.Busy(folder.directory() + ": another process has written this run since it was"
                        + " created; continue it with --resume");
            }
            Evolution evolution = evolution(evaluator);
            return continueFrom(evolution, evaluateFirst(evolution, population, observer), observer);
        }
    }

    @SuppressWarnings("try") // the claim is held for its scope, never named in it
    private Generation evolveSaved(ResumePoint point, Observer observer)
            throws IOException, InterruptedException, InputFileException {
        // The folder read may since have been swapped for another: checked before the claim
        // (which would add a lock file to the other folder) and again under it.
        folder.checkUnchanged();
        try (RunClaim claim = RunClaim.take(folder)) {
            folder.checkUnchanged();
            if (!point.finished()) {
                SavedRunCheck.check(point, threads);
            }
            point.discardUnfinished();
            if (point.lastComplete().isPresent() && point.finished()) {
                return point.lastComplete().get();
            }
            try (ParallelEvaluator evaluator = evaluator(config, life, threads)) {
                Evolution evolution = evolution(evaluator);
                Generation current = point.lastComplete().isPresent()
                        ? point.lastComplete().get()
                        : evaluateFirst(evolution, point.startPopulation().orElse(null), observer);
                return continueFrom(evolution, current, observer);
            }
        }
    }

    private Evolution evolution(ParallelEvaluator evaluator) {
        breeder = breeder(config, folder);
        return new Evolution(breeder, evaluator, config.seed());
    }

    /** The breeder of a run of {@code config} keeping its states and archives in {@code folder}. */
    static Breeder breeder(RunConfig config, RunFolder folder) {
        FolderStates states = new FolderStates(folder);
        return Breeders.of(config.ga(), config.genomeLength(), states, space(config), states);
    }

    /**
     * The behaviour space of a run of {@code config}: its descriptors with their ranges, and as the
     * QD-score's shift the largest fitness magnitude a sound life can score ({@link Trial#maxFitnessPx}).
     */
    public static BehaviourSpace space(RunConfig config) {
        BehaviourSearch behaviour = config.behaviour();
        return new BehaviourSpace(behaviour.keys(), behaviour.low(), behaviour.high(), behaviour.noveltyK(),
                behaviour.noveltyThreshold(), behaviour.mapResolution(), behaviour.mapCrossover(),
                Trial.maxFitnessPx(config.physics(), config.lifespan()));
    }

    private Generation evaluateFirst(Evolution evolution, List<Genome> start, Observer observer)
            throws IOException, InterruptedException {
        List<Genome> first = start != null ? start : evolution.randomPopulation(config.genomeLength());
        observer.generationStarted(0, first.size());
        Generation generation = evolution.first(first, progress(observer));
        finish(generation, observer);
        return generation;
    }

    private Generation continueFrom(Evolution evolution, Generation current, Observer observer)
            throws IOException, InterruptedException {
        int evaluationsPerGeneration = config.variesByGeneration() ? config.ga().populationSize()
                : config.ga().newcomersPerGeneration();
        while (current.number() < config.generations() - 1) {
            if (Thread.currentThread().isInterrupted()) {
                throw new InterruptedException("stopped after generation " + current.number());
            }
            observer.generationStarted(current.number() + 1, evaluationsPerGeneration);
            current = evolution.next(current, progress(observer));
            finish(current, observer);
        }
        return current;
    }

    private void finish(Generation generation, Observer observer) throws IOException, InterruptedException {
        try {
            folder.checkUnchanged();
            observer.generationEvaluated(generation);
            StatsFile.Row row = StatsFile.Row.of(generation);
            if (breeder instanceof MapElitesBreeder map) {
                EliteMap elites = map.mapAfter(generation.number());
                row = row.withMap(elites.coverage(), elites.qdScore());
            }
            folder.record(generation, row);
        } catch (ClosedByInterruptException e) {
            // Stopped while writing: the file being written keeps its old content (or stays absent).
            throw new InterruptedException("stopped while writing generation " + generation.number());
        }
        observer.generationDone(generation);
    }

    private static Evaluator.Progress progress(Observer observer) {
        return observer::evaluated;
    }

    public RunConfig config() {
        return config;
    }

    public RunFolder folder() {
        return folder;
    }
}
