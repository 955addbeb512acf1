package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ExecutorService;
import java.util.function.Function;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunHistory;

/**
 * What the window shows and runs, without a single widget, made of its parts: the {@link
 * RunSession} (the run shown and its control), the {@link ReplaySelection} (what is replayed
 * and why) and its {@link ReplayPlayer}, the status line's latest {@link StatusLine.Message},
 * and the {@link LifeKeeping} decision, taken again whenever what it depends on changes. Views
 * draw from it and hear of its {@link Change}s; actions only call its methods.
 *
 * <p>Confined to the Event Dispatch Thread (or, in a test, the one thread that drives it and
 * its player's clock, with a run starter that reports on that thread).
 */
final class ViewerModel {
    /** What changed, for the views to redraw. */
    enum Change {
        /** The run shown is another one, or its history was replaced: redraw list and chart. */
        HISTORY,
        /** One generation was added at the end of {@link #generations()}. */
        GENERATION_ADDED,
        /** Something else is replayed ({@link #replayed()}), or nothing. */
        REPLAYED,
        /** The run's state changed: started, paused, continued, ended, watched. */
        RUN_STATE,
        /** The running generation's progress. */
        PROGRESS,
        /** The status line's text. */
        STATUS,
        /** Whether the newest generation is followed. */
        FOLLOW,
        /** The starting population chosen for the next run. */
        START_POPULATION,
        /** Which optional views are shown ({@link #shows}). */
        VIEWS
    }

    /** The changes after which the running evolution's keeping of lives is decided again. */
    private static final Set<Change> KEEPING_DEPENDS_ON = EnumSet.of(Change.RUN_STATE, Change.GENERATION_ADDED,
            Change.REPLAYED, Change.VIEWS, Change.FOLLOW);

    /** Hears of the model, on the Event Dispatch Thread. */
    interface Listener {
        default void changed(Change change) {
        }

        /** A problem the user must hear of: a dialog, or the end of a scripted run. */
        default void problem(String title, String message) {
        }

        /** A run evolved here ended; {@code problem} is null unless it failed. */
        default void runEnded(Generation last, String problem) {
        }
    }

    private final List<Listener> listeners = new ArrayList<>();
    private final ReplayPlayer player;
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
        Runnable ended = () -> selection().replayEnded();
        this.player = clock == null ? new ReplayPlayer(ended) : new ReplayPlayer(ended, clock, simulator);
        this.session = new RunSession(version, starter, new RunSession.Events() {
            @Override
            public void changed(Change change) {
                fire(change);
            }

            @Override
            public void problem(String title, String text) {
                ViewerModel.this.problem(title, text);
            }

            @Override
            public void message(StatusLine.Message next) {
                setMessage(next);
            }

            @Override
            public void runShown(boolean follow) {
                selection.runShown(follow);
            }

            @Override
            public void generationAdded(Generation generation, boolean first) {
                selection.generationAdded(first);
            }

            @Override
            public void runEnded(Generation last, String problem) {
                for (Listener listener : List.copyOf(listeners)) {
                    listener.runEnded(last, problem);
                }
            }
        });
        this.selection = new ReplaySelection(session, player, new ReplaySelection.Events() {
            @Override
            public void changed(Change change) {
                fire(change);
            }

            @Override
            public void problem(String title, String text) {
                ViewerModel.this.problem(title, text);
            }

            @Override
            public void replaying(String caption) {
                // Never a stale "Replaying ..." about what was replayed before; other news stays.
                if (!session.busy() && message.kind().givesWayToReplay()) {
                    setMessage(StatusLine.replaying(caption));
                }
            }
        });
    }

    private ReplaySelection selection() {
        return selection;
    }

    void addListener(Listener listener) {
        listeners.add(listener);
    }

    private void fire(Change change) {
        if (change == Change.RUN_STATE) {
            // While a run evolves here, the replay shows 24 frames a second instead of 60: on two
            // cores, the window's drawing takes its time from evolution (docs/performance.md).
            player.setRunRate(session.state() == RunSession.RunState.EVOLVING);
        }
        if (KEEPING_DEPENDS_ON.contains(change)) {
            session.keepLives(LifeKeeping.worthKeeping(selection.shows(View.WHOLE_GENERATION),
                    selection.followsNewest(), player.secondsLeft(), session.counts().evaluations(),
                    session.counts().evaluationsPerSecond()));
        }
        for (Listener listener : List.copyOf(listeners)) {
            listener.changed(change);
        }
    }

    private void problem(String title, String text) {
        setMessage(new StatusLine.Message(StatusLine.Kind.PROBLEM, title + ": " + text + "."));
        for (Listener listener : List.copyOf(listeners)) {
            listener.problem(title, text);
        }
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

    // ---- the next run's start ---------------------------------------------------------------

    void chooseStartPopulation(StartPopulation population) {
        session.chooseStartPopulation(population);
    }

    Optional<StartPopulation> startPopulation() {
        return session.startPopulation();
    }

    // ---- what views read --------------------------------------------------------------------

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

    RunSession.RunState state() {
        return session.state();
    }

    /** Whether a run evolves here or is watched: then no other may start. */
    boolean busy() {
        return session.busy();
    }

    boolean evolving() {
        return session.evolving();
    }

    /** The settings of the run shown (or of the genome shown on its own), or null before any. */
    RunConfig runConfig() {
        return session.runConfig();
    }

    /** The folder of the run shown, or null. */
    Path runDirectory() {
        return session.runDirectory();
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

    /** The generation running now, or -1. */
    int runningGeneration() {
        return session.counts().running();
    }

    /** Creatures evaluated so far in the running generation, and how many it evaluates. */
    int evaluated() {
        return session.counts().evaluated();
    }

    int evaluations() {
        return session.counts().evaluations();
    }

    /** Waits until the latest run's thread has ended; call from any thread but the EDT, after a stop. */
    void awaitRunEnd() throws InterruptedException {
        session.awaitRunEnd();
    }

    /** Sets the message the status line shows when no run is evolving: news of something done. */
    void setMessage(String text) {
        setMessage(StatusLine.note(text));
    }

    private void setMessage(StatusLine.Message next) {
        message = next;
        fire(Change.STATUS);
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
