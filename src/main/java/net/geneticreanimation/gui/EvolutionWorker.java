package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.channels.ClosedByInterruptException;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import javax.swing.SwingUtilities;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.sim.RecordingLife;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * Runs one {@link EvolutionRun}, new or resumed, on its own thread, so evolving never waits
 * for the screen, and reports to a {@link Listener} on the Event Dispatch Thread: each
 * finished generation (an immutable value), progress within the running one, and how the run
 * ended.
 *
 * <p>Pause takes effect between generations: the run thread waits before it starts the next
 * one, and every finished generation is already on disk. Stop interrupts the run thread,
 * which abandons the generation in progress. Thread-safe.
 */
final class EvolutionWorker implements RunControl {
    /** Hears of the run, always on the Event Dispatch Thread. */
    interface Listener {
        void generationStarted(int number, int evaluations);

        void evaluated(int done);

        /**
         * @param evaluationsPerSecond the generation's simulation rate, for display only
         * @param lives                the generation's lives as simulated, by individual (null where
         *                             not kept), or empty if the run keeps none
         */
        void generationDone(Generation generation, double evaluationsPerSecond, List<ReplayTrack> lives);

        /** The run is over: {@code last} is its last finished generation (null if none). */
        void ended(Generation last, boolean stopped, String problem);
    }

    private final EvolutionRun run;
    private final RecordingLife lives;
    private final Listener listener;
    private final Object pauseLock = new Object();
    private final AtomicInteger latestDone = new AtomicInteger();
    private final AtomicBoolean progressPosted = new AtomicBoolean();
    private volatile Generation last;
    private boolean paused;
    private Thread thread;

    /**
     * @param run   a new or a resumed run (a resumed one first simulates its last generation again,
     *              here, off the Event Dispatch Thread)
     * @param lives the life {@code run} simulates its animals with, if it keeps them; else null
     */
    EvolutionWorker(EvolutionRun run, RecordingLife lives, Listener listener) {
        this.run = run;
        this.lives = lives;
        this.listener = listener;
    }

    synchronized void start() {
        if (thread != null) {
            throw new IllegalStateException("already started");
        }
        thread = new Thread(this::execute, "evolution");
        thread.setDaemon(true);
        thread.start();
    }

    private void execute() {
        String problem = null;
        boolean stopped = false;
        try {
            run.evolve(new Observer());
        } catch (InterruptedException | ClosedByInterruptException e) {
            // Stop may land while a file is written: the atomic write then leaves the old file.
            stopped = true;
        } catch (IOException e) {
            problem = "cannot write the run folder: " + e.getMessage();
        } catch (InputFileException e) {
            problem = "cannot continue: " + e.getMessage();
        } catch (RuntimeException e) {
            problem = "the run failed: " + e;
        }
        Generation finalGeneration = last;
        boolean wasStopped = stopped;
        String finalProblem = problem;
        SwingUtilities.invokeLater(() -> listener.ended(finalGeneration, wasStopped, finalProblem));
    }

    @Override
    public void setPaused(boolean pause) {
        synchronized (pauseLock) {
            paused = pause;
            pauseLock.notifyAll();
        }
    }

    @Override
    public boolean paused() {
        synchronized (pauseLock) {
            return paused;
        }
    }

    /** Stops the run; the generation in progress is abandoned. */
    @Override
    public synchronized void stop() {
        if (thread != null) {
            thread.interrupt();
        }
    }

    /** Waits until the run thread has ended, e.g. so that the program exits only after its last write. */
    @Override
    public void awaitEnd() throws InterruptedException {
        Thread running;
        synchronized (this) {
            running = thread;
        }
        if (running != null) {
            running.join();
        }
    }

    private final class Observer implements EvolutionRun.Observer {
        private long generationStart;
        private int evaluations;

        @Override
        public void generationStarted(int number, int count) {
            waitWhilePaused();
            evaluations = count;
            latestDone.set(0);
            generationStart = System.nanoTime();
            SwingUtilities.invokeLater(() -> listener.generationStarted(number, count));
        }

        private void waitWhilePaused() {
            synchronized (pauseLock) {
                while (paused && !Thread.currentThread().isInterrupted()) {
                    try {
                        pauseLock.wait();
                    } catch (InterruptedException e) {
                        // Stop while paused: keep the interrupt for the run, which then ends.
                        Thread.currentThread().interrupt();
                    }
                }
            }
        }

        @Override
        public void evaluated(int done) {
            latestDone.accumulateAndGet(done, Math::max);
            // One pending update at a time: worker threads never flood the Event Dispatch Thread.
            if (progressPosted.compareAndSet(false, true)) {
                SwingUtilities.invokeLater(() -> {
                    progressPosted.set(false);
                    listener.evaluated(latestDone.get());
                });
            }
        }

        @Override
        public void generationDone(Generation generation) {
            double seconds = Math.max((System.nanoTime() - generationStart) / 1e9, 1e-9);
            double rate = evaluations / seconds;
            last = generation;
            // Here, on the run thread between two evaluations, as RecordingLife.take requires.
            List<ReplayTrack> kept = lives == null ? List.of() : Collections.unmodifiableList(lives.take(generation));
            SwingUtilities.invokeLater(() -> listener.generationDone(generation, rate, kept));
        }
    }
}
