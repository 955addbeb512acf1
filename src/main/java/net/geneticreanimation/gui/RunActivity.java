package net.geneticreanimation.gui;

import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.sim.RecordingLife;

/**
 * The run control: what runs here now, if anything (a run evolving on its own thread, paused
 * or not, or a {@link RunWatcher} following a run another process writes), and its {@link
 * RunState}. It holds the handles and tells nobody: its {@link RunSession} says what changed.
 *
 * <p>Confined to the Event Dispatch Thread, but for {@link #awaitRunEnd}.
 */
final class RunActivity {
    private final RunControl.Starter starter;
    private RunState state = RunState.AT_REST;
    private RunControl run;
    /** The latest run, for the thread that waits for the window to close. */
    private volatile RunControl lastRun;
    private RunWatcher watcher;

    RunActivity(RunControl.Starter starter) {
        this.starter = starter;
    }

    /** Starts evolving {@code evolution}, reporting to {@code listener}. */
    void launch(EvolutionRun evolution, RecordingLife lives, EvolutionWorker.Listener listener) {
        state = RunState.EVOLVING;
        run = starter.start(evolution, lives, listener);
        lastRun = run;
    }

    /** Follows {@code history}, which another process writes, reporting to {@code listener}. */
    void watch(RunHistory history, RunWatcher.Listener listener) {
        state = RunState.WATCHED;
        watcher = new RunWatcher(history, listener);
        watcher.start();
    }

    /**
     * Pauses the run evolving here, or lets it go on.
     *
     * @return whether there was one to pause
     */
    boolean togglePause() {
        if (run == null) {
            return false;
        }
        boolean nowPaused = !run.paused();
        run.setPaused(nowPaused);
        state = nowPaused ? RunState.PAUSED : RunState.EVOLVING;
        return true;
    }

    /** Asks the run evolving here to stop; it says when it has ({@link #ended}). */
    boolean stopRun() {
        if (run != null) {
            run.stop();
            return true;
        }
        return false;
    }

    /**
     * Stops following a run another process writes.
     *
     * @return whether one was followed
     */
    boolean stopWatching() {
        if (watcher == null) {
            return false;
        }
        watcher.stop();
        watcher = null;
        state = RunState.AT_REST;
        return true;
    }

    /** The run evolving here ended. */
    void ended() {
        run = null;
        state = RunState.AT_REST;
    }

    /** The process writing the run watched is gone. */
    void writerGone() {
        watcher = null;
        state = RunState.AT_REST;
    }

    RunState state() {
        return state;
    }

    boolean watching() {
        return watcher != null;
    }

    /** Whether a run evolves here or is watched: then no other may start. */
    boolean busy() {
        return run != null || watcher != null;
    }

    boolean evolving() {
        return run != null;
    }

    /** Whether the run evolving here waits before its next generation. */
    boolean paused() {
        return run != null && run.paused();
    }

    /** Waits until the latest run's thread has ended; call from any thread but the EDT, after a stop. */
    void awaitRunEnd() throws InterruptedException {
        RunControl latest = lastRun;
        if (latest != null) {
            latest.awaitEnd();
        }
    }
}
