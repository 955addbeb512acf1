package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;
import net.geneticreanimation.sim.RecordingLife;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The run the window shows: which run it is ({@link RunIdentity}), its settings and whether
 * Continue may take it up. Its parts hold the rest, each by what its state is: the run control
 * ({@link RunActivity}), the generations and kept lives ({@link ShownHistory}), the running
 * generation's progress ({@link RunProgress}) and the next run's start ({@link NextStart}).
 * Starting, continuing, opening a run or a genome on its own each shows another run, whose
 * identity is new. It is the only listener of the evolution run and of the {@link RunWatcher},
 * and tells its {@link ModelListener} what changed. Confined to one thread: the Event Dispatch
 * Thread in the window, where the run and the watcher report.
 */
final class RunSession implements EvolutionWorker.Listener, RunWatcher.Listener {
    /** What the replay does when the run shown changes. */
    interface Follower {
        /** Another run is shown (its identity new); {@code follow}: replay its newest generations as they come. */
        void runShown(boolean follow);

        /** A generation was added to the run shown; {@code first}: the first a new run evolved. */
        void generationAdded(boolean first);
    }

    private final String version;
    private final ModelListener listeners;
    private final Consumer<StatusLine.Message> news;
    private final Follower follower;
    private final RunActivity activity;
    private final ShownHistory history = new ShownHistory();
    private final RunProgress progress = new RunProgress();
    private final NextStart next;
    private RunIdentity identity = new RunIdentity(0, null);
    private RunConfig runConfig;
    /** Whether the run shown is one of this program's, cut short, that nobody writes: Continue may take it up. */
    private boolean continuable;
    private boolean awaitingFirst;

    /** Tells {@code listeners} of every change, {@code news} the status line's next text, the replay of another run shown. */
    RunSession(String version, RunActivity activity, NextStart next, ModelListener listeners,
               Consumer<StatusLine.Message> news, Follower follower) {
        this.version = version;
        this.activity = activity;
        this.next = next;
        this.listeners = listeners;
        this.news = news;
        this.follower = follower;
    }

    /**
     * Starts a new run of {@code config} into {@code directory}, from the chosen starting
     * population if there is one (which the run then takes, and records in its folder), else
     * from the seed.
     */
    void startRun(RunConfig config, int threads, Path directory) {
        StartPopulation from = next.chosen().orElse(null);
        String why = activity.busy() ? "a run is going; stop it first" : RunFolderWords.whyNotNew(directory);
        if (why == null && from != null) {
            why = from.whyNotFor(config);
        }
        if (why != null) {
            listeners.problem("Cannot start", why);
            return;
        }
        RunFolder folder;
        try {
            folder = RunFolder.create(directory, config, version, from == null ? null : from.bytes());
        } catch (IOException e) {
            listeners.problem("Cannot start", e.getMessage());
            return;
        }
        next.take();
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
        if (refusedWhileBusy("Cannot continue")) {
            return;
        }
        if (history.complete()) {
            listeners.problem("Nothing to continue", history.completeText());
            return;
        }
        String claim = RunFolderWords.whyNotClaimed(history.point().folder());
        if (claim != null) {
            listeners.problem("Cannot continue", claim);
            return;
        }
        next.take();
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
        if (refusedWhileBusy("Cannot open")) {
            return;
        }
        show(history.config(), history.directory(), history.generations(), history.continuable(), true);
        if (history.beingWritten()) {
            activity.watch(history, this);
            news.accept(StatusLine.note("Watching " + history.directory() + ": another process is writing it;"
                    + " new generations appear as they are written. Nothing is written here."));
        } else {
            news.accept(StatusLine.note("Opened " + history.directory() + ": " + history.describe() + "."
                    + (history.continuable() ? " " + StatusLine.CONTINUE_ACTION + " continues it." : "")));
        }
        listeners.runStateChanged();
    }

    /**
     * Shows a genome on its own, as a run of {@code config} without a folder or generations:
     * the settings, list and chart of the run shown before go with it. Refused while a run goes.
     *
     * @return whether it is shown
     */
    boolean openGenome(RunConfig config) {
        if (refusedWhileBusy("Cannot open")) {
            return false;
        }
        show(config, null, List.of(), false, false);
        listeners.runStateChanged();
        return true;
    }

    /** Whether a run goes, so that {@code title} is refused (and said so). */
    private boolean refusedWhileBusy(String title) {
        if (activity.busy()) {
            listeners.problem(title, "a run is going; stop it first");
        }
        return activity.busy();
    }

    private void show(RunConfig config, Path directory, List<Generation> generations, boolean cutShort,
                      boolean follow) {
        activity.stopWatching();
        identity = new RunIdentity(identity.serial() + 1, directory);
        runConfig = config;
        continuable = cutShort;
        awaitingFirst = false;
        history.clear();
        progress.reset();
        generations.forEach(history::remember);
        follower.runShown(follow);
        listeners.historyShown();
    }

    /** Starts evolving from {@code runStart}, keeping lives for the replay where worth it, saying {@code text}. */
    private void launch(RunConfig config, RunStart runStart, int threads, String text) {
        RecordingLife lives = history.recordingFor(config);
        EvolutionRun evolution = lives == null ? new EvolutionRun(runStart, threads)
                : new EvolutionRun(runStart, threads, lives);
        news.accept(StatusLine.note(text));
        activity.launch(evolution, lives, this);
        listeners.runStateChanged();
        listeners.statusChanged();
    }

    private void add(Generation generation) {
        history.remember(generation);
        listeners.generationAdded(generation);
        boolean first = awaitingFirst;
        awaitingFirst = false;
        follower.generationAdded(first);
    }

    void togglePause() {
        if (activity.togglePause()) {
            listeners.runStateChanged();
            listeners.statusChanged();
        }
    }

    /** Stops a run evolving here (the generation in progress is abandoned), or stops watching one. */
    void stop() {
        if (!activity.stopRun() && activity.stopWatching()) {
            news.accept(StatusLine.note("Stopped watching " + identity.folder() + "."));
            listeners.runStateChanged();
        }
    }

    @Override
    public void generationStarted(int number, int count) {
        progress.started(number, count);
        listeners.progressed();
        listeners.statusChanged();
    }

    @Override
    public void evaluated(int done) {
        progress.evaluated(done);
        listeners.progressed();
    }

    @Override
    public void generationDone(Generation generation, double rate, List<ReplayTrack> lives) {
        history.keepLives(generation.number(), lives);
        progress.done(rate);
        add(generation);
        listeners.progressed();
        listeners.statusChanged();
    }

    @Override
    public void ended(Generation last, boolean stopped, String runProblem) {
        activity.ended();
        progress.ended();
        continuable = history.generations().size() < runConfig.generations();
        news.accept(StatusLine.ended(history.generations().size(), stopped, runProblem, history.best(),
                identity.folder(), continuable));
        listeners.runStateChanged();
        listeners.progressed();
        listeners.runEnded(last, runProblem);
    }

    @Override
    public void appeared(List<Generation> added) {
        if (!activity.watching()) {
            return;
        }
        added.forEach(this::add);
        listeners.statusChanged();
    }

    @Override
    public void writerGone(RunHistory last, String how) {
        if (!activity.watching()) {
            return;
        }
        activity.writerGone();
        continuable = last.continuable();
        news.accept(StatusLine.note("The process writing " + identity.folder() + " " + how + ": "
                + last.describe() + "." + (continuable ? " " + StatusLine.CONTINUE_ACTION + " continues it." : "")));
        listeners.runStateChanged();
    }

    // ---- what the rest reads ----------------------------------------------------------------

    RunIdentity identity() {
        return identity;
    }

    /** The generations of the run shown, its best so far and the newest generation's kept lives. */
    ShownHistory history() {
        return history;
    }

    /** The settings of the run shown, or null before any. */
    RunConfig runConfig() {
        return runConfig;
    }

    /** The folder of the run shown if Continue may take it up (one of ours, cut short, at rest); else empty. */
    Optional<Path> continuableFolder() {
        return continuable && !activity.busy() && identity.folder() != null ? Optional.of(identity.folder()) : Optional.empty();
    }

    /** The running generation's progress. */
    RunProgress counts() {
        return progress;
    }

    /** The running run's progress for the status line, or null unless a run evolves here and a generation runs. */
    StatusLine.Progress progress() {
        return activity.evolving() ? progress.forStatus(runConfig.generations(), activity.paused(), history) : null;
    }

    /** Stops the watcher or the run. */
    void dispose() {
        stop();
    }
}
