package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Generation;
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

    private final String version;
    private final RunControl.Starter starter;
    private final Events events;
    /** The generations of the run shown, its best so far and the newest generation's kept lives. */
    private final ShownHistory history = new ShownHistory();
    private RunIdentity identity = new RunIdentity(0, null);
    private RunState state = RunState.AT_REST;
    private RunConfig runConfig;
    /** Whether the run shown is one of this program's, cut short, that nobody writes: Continue may take it up. */
    private boolean continuable;
    private boolean awaitingFirst;
    private RunControl run;
    /** The latest run, for the thread that waits for the window to close. */
    private volatile RunControl lastRun;
    private RunWatcher watcher;
    private final RunProgress progress = new RunProgress();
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
        String why = RunFolderWords.whyNotNew(directory);
        if (why != null) {
            events.problem("Cannot start", why);
            return;
        }
        StartPopulation from = start;
        if (from != null && from.whyNotFor(config) != null) {
            events.problem("Cannot start", from.whyNotFor(config));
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
        launch(config, RunStart.fresh(config, folder, from == null ? null : from.genomes()), threads,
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
        String claim = RunFolderWords.whyNotClaimed(history.point().folder());
        if (claim != null) {
            events.problem("Cannot continue", claim);
            return;
        }
        start = null;
        events.changed(ViewerModel.Change.START_POPULATION);
        show(history.config(), history.directory(), history.generations(), false, true);
        awaitingFirst = history.generations().isEmpty();
        launch(history.config(), RunStart.saved(history.point()), threads,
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

    /** Whether the running evolution keeps its worms' lives from now on (see {@link LifeKeeping}). */
    void keepLives(boolean keep) {
        history.keepLives(keep);
    }

    private void show(RunConfig config, Path directory, List<Generation> history, boolean cutShort, boolean follow) {
        stopWatching();
        identity = new RunIdentity(identity.serial() + 1, directory);
        runConfig = config;
        continuable = cutShort;
        awaitingFirst = false;
        this.history.clear();
        progress.reset();
        history.forEach(this.history::remember);
        events.runShown(follow);
        events.changed(ViewerModel.Change.HISTORY);
    }

    /** Starts evolving from {@code runStart}, keeping lives for the replay where worth it, saying {@code text}. */
    private void launch(RunConfig config, RunStart runStart, int threads, String text) {
        RecordingLife lives = history.recordingFor(config);
        EvolutionRun next = lives == null ? new EvolutionRun(runStart, threads) : new EvolutionRun(runStart, threads, lives);
        state = RunState.EVOLVING;
        events.message(StatusLine.note(text));
        run = starter.start(next, lives, this);
        lastRun = run;
        events.changed(ViewerModel.Change.RUN_STATE);
        events.changed(ViewerModel.Change.STATUS);
    }

    private void add(Generation generation) {
        history.remember(generation);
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
        progress.started(number, count);
        events.changed(ViewerModel.Change.PROGRESS);
        events.changed(ViewerModel.Change.STATUS);
    }

    @Override
    public void evaluated(int done) {
        progress.evaluated(done);
        events.changed(ViewerModel.Change.PROGRESS);
    }

    @Override
    public void generationDone(Generation generation, double rate, List<ReplayTrack> lives) {
        history.keepLives(generation.number(), lives);
        progress.done(rate);
        add(generation);
        events.changed(ViewerModel.Change.PROGRESS);
        events.changed(ViewerModel.Change.STATUS);
    }

    @Override
    public void ended(Generation last, boolean stopped, String runProblem) {
        run = null;
        progress.ended();
        state = RunState.AT_REST;
        continuable = history.generations().size() < runConfig.generations();
        events.message(StatusLine.ended(history.generations().size(), stopped, runProblem, history.best(),
                identity.folder(), continuable));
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

    /** The generations of the run shown, its best so far and the newest generation's kept lives. */
    ShownHistory history() {
        return history;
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

    /** The running generation's progress. */
    RunProgress counts() {
        return progress;
    }

    /** The running run's progress for the status line, or null unless a run evolves here and a generation runs. */
    StatusLine.Progress progress() {
        int running = progress.running();
        if (run == null || running < 0) {
            return null;
        }
        boolean finished = history.newest().map(g -> g.number() == running).orElse(false);
        return new StatusLine.Progress(running, runConfig.generations(), run.paused(), finished,
                progress.evaluationsPerSecond(), history.best());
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
