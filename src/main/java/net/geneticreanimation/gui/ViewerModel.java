package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import java.util.function.Function;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunHistory;

/**
 * The window's model: what the window shows and runs, without a single widget. It is the one
 * object the views, the actions and the window's unit tests speak to (they drive it without a
 * display), so none of them depends on how it is made: of the {@link RunSession} (the run
 * shown) with its {@link RunActivity} (what runs) and {@link NextStart}, the {@link
 * ReplaySelection} (what is replayed and why) and its {@link ReplayPlayer}, and the status
 * line's latest {@link StatusLine.Message}. Most of its methods hand on to one part; it decides
 * itself only what spans them: whether the running evolution keeps lives ({@link LifeKeeping}),
 * the replay's frame rate while a run evolves, and what a replay's caption does to the status
 * line. Views hear of it through a {@link ModelListener}.
 *
 * <p>Confined to the Event Dispatch Thread (or, in a test, the one thread that drives it and
 * its player's clock, with a run starter that reports on that thread).
 */
final class ViewerModel {
    private final ModelListeners listeners = new ModelListeners();
    private final ReplayPlayer player;
    private final RunActivity activity;
    private final NextStart next;
    private final RunSession session;
    private final ReplaySelection selection;
    private StatusLine.Message message = StatusLine.READY;

    ViewerModel(String version) {
        this(version, RunControl.Starter.WORKER, null, null);
    }

    /**
     * @param starter   starts the thread of each run
     * @param clock     the replay's frame clock (null: a Swing timer)
     * @param simulator where replays are simulated (null: a replay thread of the player's own)
     */
    ViewerModel(String version, RunControl.Starter starter, Function<Runnable, FrameClock> clock,
                ExecutorService simulator) {
        Runnable ended = this::replayEnded;
        this.player = clock == null ? new ReplayPlayer(ended) : new ReplayPlayer(ended, clock, simulator);
        this.activity = new RunActivity(starter);
        this.next = new NextStart(listeners, this::setMessage, activity::busy);
        this.session = new RunSession(version, activity, next, listeners, this::setMessage,
                new RunSession.Follower() {
                    @Override
                    public void runShown(boolean follow) {
                        selection.runShown(follow);
                    }

                    @Override
                    public void generationAdded(boolean first) {
                        selection.generationAdded(first);
                    }
                });
        this.selection = new ReplaySelection(session, player, listeners, caption -> {
            // Never a stale "Replaying ..." about what was replayed before; other news stays.
            if (!activity.busy() && message.kind().givesWayToReplay()) {
                setMessage(StatusLine.replaying(caption));
            }
        });
        // Heard first, before any view: the decisions that span the parts.
        listeners.add(new ModelListener() {
            @Override
            public void runStateChanged() {
                // While a run evolves here, the replay shows 24 frames a second instead of 60: on two
                // cores, the window's drawing takes its time from evolution (docs/performance.md).
                player.setRunRate(activity.state() == RunState.EVOLVING);
            }

            @Override
            public void problem(String title, String text) {
                setMessage(new StatusLine.Message(StatusLine.Kind.PROBLEM, title + ": " + text + "."));
            }
        });
        listeners.add(new LifeKeeping(selection, player, session));
    }

    private void replayEnded() {
        selection.replayEnded();
    }

    void addListener(ModelListener listener) {
        listeners.add(listener);
    }

    // ---- the run ----------------------------------------------------------------------------

    /** See {@link RunSession#startRun}. */
    void startRun(RunConfig config, int threads, Path directory) {
        session.startRun(config, threads, directory);
    }

    /** See {@link RunSession#continueRun}. */
    void continueRun(RunHistory history, int threads) {
        session.continueRun(history, threads);
    }

    /** See {@link RunSession#open}. */
    void open(RunHistory history) {
        session.open(history);
    }

    /**
     * Shows {@code chosen}, a genome on its own (say from a file), in place of the run shown:
     * its settings, and no list or chart; then replays it. Refused while a run goes.
     */
    void openGenome(Replayable chosen, String text) {
        if (session.openGenome(chosen.config())) {
            selection.replayChosen(chosen);
            if (selection.replayed() == chosen) {
                // Else the reason it cannot be replayed stays on the line.
                setMessage(new StatusLine.Message(StatusLine.Kind.REPLAYING, text));
            }
        }
    }

    /** Pauses the run evolving here, or lets it go on. */
    void togglePause() {
        session.togglePause();
    }

    /** Stops a run evolving here (the generation in progress is abandoned), or stops watching one. */
    void stop() {
        session.stop();
    }

    // ---- the replay -------------------------------------------------------------------------

    /** The user chose generation {@code number}: replay its best, and stop following the newest. */
    void chooseGeneration(int number) {
        selection.chooseGeneration(number);
    }

    /** Replays the previous ({@code delta} −1) or next (+1) generation's best. */
    void stepGeneration(int delta) {
        selection.stepGeneration(delta);
    }

    void replayGeneration(int number) {
        selection.replayGeneration(number);
    }

    /** See {@link ReplaySelection#chooseIndividual}. */
    void chooseIndividual(int number, int index) {
        selection.chooseIndividual(number, index);
    }

    /** See {@link ReplaySelection#replayedIndividual}. */
    int replayedIndividual() {
        return selection.replayedIndividual();
    }

    /** See {@link ReplaySelection#companionIndividual}. */
    int companionIndividual(int k) {
        return selection.companionIndividual(k);
    }

    /** Shows or hides an optional view; showing the whole generation replays the current one with it. */
    void setShown(View view, boolean show) {
        selection.setShown(view, show);
    }

    boolean shows(View view) {
        return selection.shows(view);
    }

    void setFollowNewest(boolean follow) {
        selection.setFollowNewest(follow);
    }

    /** See {@link ReplaySelection#setHeld}. */
    void setHeld(boolean pointerOver) {
        selection.setHeld(pointerOver);
    }

    /** See {@link NextStart#choose}. */
    void chooseStartPopulation(StartPopulation population) {
        next.choose(population);
    }

    Optional<StartPopulation> startPopulation() {
        return next.chosen();
    }

    /** Which run is shown. */
    RunIdentity runIdentity() {
        return session.identity();
    }

    /** The generations of the run shown, oldest first; unmodifiable, and live. */
    List<Generation> generations() {
        return session.history().generations();
    }

    Optional<Generation> generation(int number) {
        return session.history().generation(number);
    }

    /** The position of generation {@code number} in {@link #generations()}, or -1. */
    int indexOf(int number) {
        return session.history().indexOf(number);
    }

    RunState state() {
        return activity.state();
    }

    /** Whether a run evolves here or is watched: then no other may start. */
    boolean busy() {
        return activity.busy();
    }

    boolean evolving() {
        return activity.evolving();
    }

    /** The settings of the run shown (or of the genome shown on its own), or null before any. */
    RunConfig runConfig() {
        return session.runConfig();
    }

    /** The folder of the run shown, or null. */
    Path runDirectory() {
        return session.identity().folder();
    }

    /** See {@link RunSession#continuableFolder}. */
    Optional<Path> continuableFolder() {
        return session.continuableFolder();
    }

    /** What is replayed now, or null. */
    Replayable replayed() {
        return selection.replayed();
    }

    /** The generation of the run shown that is replayed, or -1 (nothing, or a genome from elsewhere). */
    int replayedGeneration() {
        return selection.replayedGeneration();
    }

    ReplayPlayer player() {
        return player;
    }

    boolean followsNewest() {
        return selection.followsNewest();
    }

    /** The fittest genome of the run shown so far, or null before its first generation. */
    Replayable bestSoFar() {
        return session.history().bestSoFar() == null ? null : Replayable.of(session.history().bestSoFar(),
                "best so far (generation " + session.history().bestSoFarGeneration() + ")", session.identity(),
                session.history().bestSoFarGeneration(), session.runConfig());
    }

    /** The running generation's progress: which runs, how many of its creatures are evaluated of how many. */
    RunProgress counts() {
        return session.counts();
    }

    /** Waits until the latest run's thread has ended; call from any thread but the EDT, after a stop. */
    void awaitRunEnd() throws InterruptedException {
        activity.awaitRunEnd();
    }

    /** Sets the message the status line shows when no run is evolving: news of something done. */
    void setMessage(String text) {
        setMessage(StatusLine.note(text));
    }

    private void setMessage(StatusLine.Message text) {
        message = text;
        listeners.statusChanged();
    }

    /** The latest message, whatever the status line shows now. */
    StatusLine.Message message() {
        return message;
    }

    /** The status line: the running generation while evolving, else the latest message. */
    String status() {
        return StatusLine.format(message, session.progress());
    }

    /** Stops the replay, the watcher and any run. */
    void dispose() {
        session.dispose();
        player.dispose();
    }
}
