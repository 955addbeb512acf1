package net.geneticreanimation.gui;

/**
 * The running generation's progress, as the evolution reports it: which generation runs (-1:
 * none), how many of its creatures are evaluated of how many, and the latest rate of
 * evaluations. Confined to the thread of its {@link RunSession}.
 */
final class RunProgress {
    private int running = -1;
    private int evaluated;
    private int evaluations;
    private double evaluationsPerSecond;

    /** No generation runs, and no rate is known: another run is shown. */
    void reset() {
        running = -1;
        evaluationsPerSecond = 0;
    }

    /** The run ended: no generation runs. */
    void ended() {
        running = -1;
    }

    void started(int number, int count) {
        running = number;
        evaluated = 0;
        evaluations = count;
    }

    void evaluated(int done) {
        evaluated = done;
    }

    /** The running generation is done, at {@code rate} evaluations per second. */
    void done(double rate) {
        evaluated = evaluations;
        evaluationsPerSecond = rate;
    }

    /** The generation running now, or -1. */
    int running() {
        return running;
    }

    /** Creatures evaluated so far in the running generation. */
    int evaluated() {
        return evaluated;
    }

    /** How many the running generation evaluates. */
    int evaluations() {
        return evaluations;
    }

    double evaluationsPerSecond() {
        return evaluationsPerSecond;
    }

    /** What the status line says of the running generation of a run of {@code generations}, or null if none runs. */
    StatusLine.Progress forStatus(int generations, boolean paused, ShownHistory history) {
        if (running < 0) {
            return null;
        }
        boolean finished = history.newest().map(g -> g.number() == running).orElse(false);
        return new StatusLine.Progress(running, generations, paused, finished, evaluationsPerSecond, history.best());
    }

    /** How long a generation takes to evaluate, in seconds at the latest rate: infinite before any rate is known. */
    double secondsPerGeneration() {
        return evaluationsPerSecond > 0 ? evaluations / evaluationsPerSecond : Double.POSITIVE_INFINITY;
    }
}
