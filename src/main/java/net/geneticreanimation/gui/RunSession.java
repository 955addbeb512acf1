package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;
import net.geneticreanimation.sim.RecordingLife;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The run the window shows, and its control: which run it is ({@link RunIdentity}), its
 * settings, folder and generations (each stored here once), whether it evolves here, is paused,
 * is watched while another process writes it, or is at rest; the running generation's progress;
 * the next run's starting population. Starting, continuing, opening a run or a genome on its
 * own each shows another run, whose identity is new. It is the only listener of the evolution
 * run ({@link RunControl}) and of the {@link RunWatcher}, and tells its {@link Events} of all.
 *
 * <p>Confined to one thread: the Event Dispatch Thread in the window, where the run and the
 * watcher report.
 */
final class RunSession implements EvolutionWorker.Listener, RunWatcher.Listener {
    /** What the session tells the rest of the model. */
    interface Events {
        void changed(ViewerModel.Change change);

        /** Something the user asked for cannot be done. */
        void problem(String title, String text);

        void message(StatusLine.Message message);

        /** Another run is shown (its identity new); {@code follow}: replay its newest generations as they come. */
        void runShown(boolean follow);

        /** A generation was added to the run shown; {@code first}: the first a new run evolved. */
        void generationAdded(Generation generation, boolean first);

        /** A run evolved here ended; {@code problem} is null unless it failed. */
        void runEnded(Generation last, String problem);
    }

    /** What the run shown is doing. */
    enum RunState {
        /** Nothing runs: no run, or a run finished, stopped or opened from a folder. */
        AT_REST,
        EVOLVING,
        /** Evolving, but waiting before the next generation. */
        PAUSED,
        /** Another process writes the run; its new generations are shown as they appear. */
        WATCHED
    }

    /** A population read from a file for the next run to start from. */
    /** The bytes are the file's as read, kept for the run folder's copy; shared, not copied: read them only. */
    record StartPopulation(Path file, List<Genome> genomes, byte[] bytes) {
        StartPopulation {
            genomes = List.copyOf(genomes);
        }
    }

    private final String version;
    private final RunControl.Starter starter;
    private final Events events;
    private final List<Generation> generations = new ArrayList<>();
    private RunIdentity identity = new RunIdentity(0, null);
    private RunState state = RunState.AT_REST;
    private RunConfig runConfig;
    private Individual bestSoFar;
    private int bestSoFarGeneration;
    /** Whether the run shown is one of this program's, cut short, that nobody writes: Continue may take it up. */
    private boolean continuable;
    private boolean awaitingFirst;
    private RunControl run;
    /** The latest run, for the thread that waits for the window to close. */
    private volatile RunControl lastRun;
    private RunWatcher watcher;
    /** The running evolution's lives, kept only when the replay will soon want them; null if none. */
    private RecordingLife keptLives;
    /** The newest generation's lives as the run simulated them, by individual (null where not kept). */
    private List<ReplayTrack> newestLives = List.of();
    private int newestLivesGeneration = -1;
    private int running = -1;
    private int evaluated;
    private int evaluations;
    private double evaluationsPerSecond;
    private StartPopulation start;

    RunSession(String version, RunControl.Starter starter, Events events) {
        this.version = version;
        this.starter = starter;
        this.events = events;
    }

    /**
     * Starts a new run of {@code config} into {@code directory}, from the chosen starting
     * population if there is one (which the run then takes, and records in its folder), else
     * from the seed.
     */
    void startRun(RunConfig config, int threads, Path directory) {
        if (busy()) {
            events.problem("Cannot start", "a run is going; stop it first");
            return;
        }
        String why = ViewerModel.whyNotNewRunFolder(directory);
        if (why != null) {
            events.problem("Cannot start", why);
            return;
        }
        StartPopulation from = start;
        if (from != null && from.genomes().get(0).length() != config.genomeLength()) {
            events.problem("Cannot start", from.file() + " holds genomes of " + from.genomes().get(0).length()
                    + " weights, but the settings need " + config.genomeLength() + " (" + config.brainSettings() + ")");
            return;
        }
        RunFolder folder;
        try {
            folder = RunFolder.create(directory, config, version, from == null ? null : from.bytes());
        } catch (IOException e) {
            events.problem("Cannot start", e.getMessage());
            return;
        }
        start = null;
        events.changed(ViewerModel.Change.START_POPULATION);
        show(config, folder.directory(), List.of(), false, true);
        awaitingFirst = true;
        RecordingLife lives = keptLives(config);
        RunStart runStart = RunStart.fresh(config, folder, from == null ? null : from.genomes());
        EvolutionRun next = lives == null ? new EvolutionRun(runStart, threads) : new EvolutionRun(runStart, threads, lives);
        begin(() -> starter.start(next, lives, this),
                "Evolving into " + folder.directory() + " ...");
    }

    /**
     * Continues the cut-short run {@code history} (already shown or not) with {@code threads}
     * threads, as {@code evolve --resume} does; the caller has asked the user.
     */
    void continueRun(RunHistory history, int threads) {
        if (busy()) {
            events.problem("Cannot continue", "a run is going; stop it first");
            return;
        }
        if (history.complete()) {
            events.problem("Nothing to continue", history.completeText());
            return;
        }
        try {
            // Claimed and let go at once, so that a folder another process writes changes nothing here;
            // the run claims it again for as long as it writes.
            RunClaim.take(history.point().folder()).close();
        } catch (RunClaim.Busy e) {
            events.problem("Cannot continue", e.getMessage());
            return;
        } catch (IOException e) {
            events.problem("Cannot continue", "cannot write the run folder: " + e.getMessage());
            return;
        }
        start = null;
        events.changed(ViewerModel.Change.START_POPULATION);
        show(history.config(), history.directory(), history.generations(), false, true);
        awaitingFirst = history.generations().isEmpty();
        RecordingLife lives = keptLives(history.config());
        RunStart runStart = RunStart.saved(history.point());
        EvolutionRun next = lives == null ? new EvolutionRun(runStart, threads) : new EvolutionRun(runStart, threads, lives);
        begin(() -> starter.start(next, lives, this),
                "Continuing " + history.directory() + " at generation " + history.point().nextGeneration()
                        + " of 0.." + (history.config().generations() - 1) + " ...");
    }

    /**
     * Shows the run in {@code history} without writing anything: its whole history, replayable;
     * while another process writes it, new generations as they appear.
     */
    void open(RunHistory history) {
        if (busy()) {
            events.problem("Cannot open", "a run is going; stop it first");
            return;
        }
        show(history.config(), history.directory(), history.generations(), history.continuable(), true);
        if (history.beingWritten()) {
            state = RunState.WATCHED;
            watcher = new RunWatcher(history, this);
            watcher.start();
            events.message(StatusLine.note("Watching " + history.directory() + ": another process is writing it;"
                    + " new generations appear as they are written. Nothing is written here."));
        } else {
            events.message(StatusLine.note("Opened " + history.directory() + ": " + history.describe() + "."
                    + (history.continuable() ? " " + StatusLine.CONTINUE_ACTION + " continues it." : "")));
        }
        events.changed(ViewerModel.Change.RUN_STATE);
    }

    /**
     * Shows a genome on its own, as a run of {@code config} without a folder or generations:
     * the settings, list and chart of the run shown before go with it. Refused while a run goes.
     *
     * @return whether it is shown
     */
    boolean openGenome(RunConfig config) {
        if (busy()) {
            events.problem("Cannot open", "a run is going; stop it first");
            return false;
        }
        show(config, null, List.of(), false, false);
        events.changed(ViewerModel.Change.RUN_STATE);
        return true;
    }

    /**
     * A life that keeps a generation's worms as they are evaluated, so the newest generation
     * replays without being simulated again; null if a generation of them would take too much
     * memory. It keeps them only when told ({@link #keepLives}).
     */
    private RecordingLife keptLives(RunConfig config) {
        // A terrain drawn anew each generation is not the config's: those lives are simulated again when shown.
        keptLives = !config.variesByGeneration()
                && RecordingLife.worthIt(config.blueprint(), config.lifespan(), config.ga().populationSize())
                ? new RecordingLife(config.physics(), config.blueprint(), config.lifespan())
                : null;
        return keptLives;
    }

    /** Whether the running evolution keeps its worms' lives from now on (see {@link LifeKeeping}). */
    void keepLives(boolean keep) {
        if (keptLives != null) {
            keptLives.keep(keep);
        }
    }

    private void show(RunConfig config, Path directory, List<Generation> history, boolean cutShort, boolean follow) {
        stopWatching();
        identity = new RunIdentity(identity.serial() + 1, directory);
        newestLives = List.of();
        newestLivesGeneration = -1;
        keptLives = null;
        runConfig = config;
        continuable = cutShort;
        awaitingFirst = false;
        generations.clear();
        bestSoFar = null;
        running = -1;
        evaluationsPerSecond = 0;
        history.forEach(this::remember);
        events.runShown(follow);
        events.changed(ViewerModel.Change.HISTORY);
    }

    private void begin(java.util.function.Supplier<RunControl> starting, String text) {
        state = RunState.EVOLVING;
        events.message(StatusLine.note(text));
        run = starting.get();
        lastRun = run;
        events.changed(ViewerModel.Change.RUN_STATE);
        events.changed(ViewerModel.Change.STATUS);
    }

    /** Adds a finished generation and keeps the best so far: the first to reach the top fitness. */
    private void remember(Generation generation) {
        generations.add(generation);
        Individual best = generation.best();
        if (bestSoFar == null || best.fitness() > bestSoFar.fitness()) {
            bestSoFar = best;
            bestSoFarGeneration = generation.number();
        }
    }

    private void add(Generation generation) {
        remember(generation);
        events.changed(ViewerModel.Change.GENERATION_ADDED);
        boolean first = awaitingFirst;
        awaitingFirst = false;
        events.generationAdded(generation, first);
    }

    void togglePause() {
        if (run == null) {
            return;
        }
        boolean nowPaused = !run.paused();
        run.setPaused(nowPaused);
        state = nowPaused ? RunState.PAUSED : RunState.EVOLVING;
        events.changed(ViewerModel.Change.RUN_STATE);
        events.changed(ViewerModel.Change.STATUS);
    }

    /** Stops a run evolving here (the generation in progress is abandoned), or stops watching one. */
    void stop() {
        if (run != null) {
            run.stop();
        } else if (watcher != null) {
            stopWatching();
            events.message(StatusLine.note("Stopped watching " + identity.folder() + "."));
            events.changed(ViewerModel.Change.RUN_STATE);
        }
    }

    private void stopWatching() {
        if (watcher != null) {
            watcher.stop();
            watcher = null;
            state = RunState.AT_REST;
        }
    }

    @Override
    public void generationStarted(int number, int count) {
        running = number;
        evaluated = 0;
        evaluations = count;
        events.changed(ViewerModel.Change.PROGRESS);
        events.changed(ViewerModel.Change.STATUS);
    }

    @Override
    public void evaluated(int done) {
        evaluated = done;
        events.changed(ViewerModel.Change.PROGRESS);
    }

    @Override
    public void generationDone(Generation generation, double rate, List<ReplayTrack> lives) {
        newestLives = lives;
        newestLivesGeneration = generation.number();
        evaluated = evaluations;
        evaluationsPerSecond = rate;
        add(generation);
        events.changed(ViewerModel.Change.PROGRESS);
        events.changed(ViewerModel.Change.STATUS);
    }

    @Override
    public void ended(Generation last, boolean stopped, String runProblem) {
        run = null;
        running = -1;
        state = RunState.AT_REST;
        continuable = generations.size() < runConfig.generations();
        events.message(StatusLine.ended(generations.size(), stopped, runProblem, best(), identity.folder(),
                continuable));
        events.changed(ViewerModel.Change.RUN_STATE);
        events.changed(ViewerModel.Change.PROGRESS);
        events.runEnded(last, runProblem);
    }

    @Override
    public void appeared(List<Generation> added) {
        if (watcher == null) {
            return;
        }
        for (Generation generation : added) {
            add(generation);
        }
        events.changed(ViewerModel.Change.STATUS);
    }

    @Override
    public void writerGone(RunHistory last, String how) {
        if (watcher == null) {
            return;
        }
        watcher = null;
        state = RunState.AT_REST;
        continuable = last.continuable();
        events.message(StatusLine.note("The process writing " + identity.folder() + " " + how + ": "
                + last.describe() + "." + (continuable ? " " + StatusLine.CONTINUE_ACTION + " continues it." : "")));
        events.changed(ViewerModel.Change.RUN_STATE);
    }

    // ---- the next run's start ---------------------------------------------------------------

    void chooseStartPopulation(StartPopulation population) {
        if (busy()) {
            events.problem("Cannot change the start", "a run is going; stop it first");
            return;
        }
        start = population;
        events.changed(ViewerModel.Change.START_POPULATION);
        events.message(StatusLine.note("The next run starts from " + population.file() + " ("
                + population.genomes().size() + " individuals). Press F5 to start."));
    }

    Optional<StartPopulation> startPopulation() {
        return Optional.ofNullable(start);
    }

    // ---- what the rest reads ----------------------------------------------------------------

    RunIdentity identity() {
        return identity;
    }

    /** The generations of the run shown, oldest first; unmodifiable, and live. */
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

    /** The newest generation, if any. */
    Optional<Generation> newest() {
        return generations.isEmpty() ? Optional.empty() : Optional.of(generations.get(generations.size() - 1));
    }

    RunState state() {
        return state;
    }

    /** Whether a run evolves here or is watched: then no other may start. */
    boolean busy() {
        return run != null || watcher != null;
    }

    boolean evolving() {
        return run != null;
    }

    /** The settings of the run shown, or null before any. */
    RunConfig runConfig() {
        return runConfig;
    }

    /** The folder of the run shown, or null (none yet, or a genome on its own). */
    Path runDirectory() {
        return identity.folder();
    }

    /** The folder of the run shown if Continue may take it up (one of ours, cut short, at rest); else empty. */
    Optional<Path> continuableFolder() {
        return continuable && !busy() && identity.folder() != null ? Optional.of(identity.folder()) : Optional.empty();
    }

    /** The fittest genome of the run shown so far, and its generation; null before its first generation. */
    Individual bestSoFar() {
        return bestSoFar;
    }

    int bestSoFarGeneration() {
        return bestSoFarGeneration;
    }

    StatusLine.Best best() {
        return bestSoFar == null ? null : new StatusLine.Best(bestSoFar.fitness(), bestSoFarGeneration);
    }

    /** The generation running now, or -1. */
    int runningGeneration() {
        return running;
    }

    /** Creatures evaluated so far in the running generation, and how many it evaluates. */
    int evaluated() {
        return evaluated;
    }

    int evaluations() {
        return evaluations;
    }

    double evaluationsPerSecond() {
        return evaluationsPerSecond;
    }

    /** The running run's progress for the status line, or null unless a run evolves here and a generation runs. */
    StatusLine.Progress progress() {
        if (run == null || running < 0) {
            return null;
        }
        boolean finished = newest().map(g -> g.number() == running).orElse(false);
        return new StatusLine.Progress(running, runConfig.generations(), run.paused(), finished,
                evaluationsPerSecond, best());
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

    /** Waits until the latest run's thread has ended; call from any thread but the EDT, after a stop. */
    void awaitRunEnd() throws InterruptedException {
        RunControl latest = lastRun;
        if (latest != null) {
            latest.awaitEnd();
        }
    }

    /** Stops the watcher and any run. */
    void dispose() {
        stop();
        stopWatching();
    }
}
