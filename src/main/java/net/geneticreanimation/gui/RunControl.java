package net.geneticreanimation.gui;

import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.sim.RecordingLife;

/** A run carried out on a thread of its own: what the window may ask of it. Thread-safe. */
interface RunControl {
    boolean paused();

    /** Makes the run wait before its next generation, or go on. */
    void setPaused(boolean pause);

    /** Stops the run; the generation in progress is abandoned. */
    void stop();

    /** Waits until the run's thread has ended; never on the Event Dispatch Thread. */
    void awaitEnd() throws InterruptedException;

    /** Starts the thread that carries out a run; the window's starts an {@link EvolutionWorker}. */
    interface Starter {
        /** Starts {@code run}, new or resumed, reporting to {@code listener}. */
        RunControl start(EvolutionRun run, RecordingLife lives, EvolutionWorker.Listener listener);

        /** Each run on an {@link EvolutionWorker} thread. */
        Starter WORKER = (run, lives, listener) -> {
            EvolutionWorker worker = new EvolutionWorker(run, lives, listener);
            worker.start();
            return worker;
        };
    }
}
