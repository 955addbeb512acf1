package net.geneticreanimation.gui;

import java.util.List;
import javax.swing.SwingUtilities;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;

/**
 * Follows a run that another process writes, without writing anything: a thread of its own
 * reads the folder again every {@value #POLL_MS} ms and hands each newly complete generation to
 * the {@link Listener} on the Event Dispatch Thread, until the writer is gone (the run is
 * complete, or was stopped or killed) or {@link #stop} is called. Only new generation files are
 * read each time, so following a long run costs little. Thread-safe.
 */
final class RunWatcher {
    /** How often the folder is read again: often enough to look live, rarely enough to cost nothing. */
    static final int POLL_MS = 500;

    /** Hears of the watched run on the Event Dispatch Thread. */
    interface Listener {
        void appeared(List<Generation> added);

        /** The writer is gone; {@code how} says how, e.g. "finished the run". */
        void writerGone(RunHistory last, String how);
    }

    private final RunHistory first;
    private final Listener listener;
    private final Thread thread;
    private volatile boolean stopped;

    RunWatcher(RunHistory first, Listener listener) {
        this.first = first;
        this.listener = listener;
        this.thread = new Thread(this::watch, "run-watcher");
        thread.setDaemon(true);
    }

    void start() {
        thread.start();
    }

    void stop() {
        stopped = true;
        thread.interrupt();
    }

    private void watch() {
        RunHistory latest = first;
        try {
            while (!stopped) {
                Thread.sleep(POLL_MS);
                RunHistory now;
                try {
                    now = RunHistory.readAfter(first.directory(), latest.generations());
                } catch (InputFileException | InvalidSettingException e) {
                    // Mid-write, a file may be briefly absent or a generation only partly written: next time.
                    continue;
                }
                int known = latest.generations().size();
                if (now.generations().size() > known) {
                    List<Generation> added = List.copyOf(now.generations().subList(known, now.generations().size()));
                    SwingUtilities.invokeLater(() -> {
                        if (!stopped) {
                            listener.appeared(added);
                        }
                    });
                }
                latest = now;
                if (!now.beingWritten()) {
                    RunHistory last = now;
                    String how = now.complete() ? "finished the run" : "stopped";
                    SwingUtilities.invokeLater(() -> {
                        if (!stopped) {
                            listener.writerGone(last, how);
                        }
                    });
                    return;
                }
            }
        } catch (InterruptedException e) {
            // stopped
        }
    }
}
