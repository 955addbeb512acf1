package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.function.LongSupplier;
import net.geneticreanimation.experiment.Experiment;
import net.geneticreanimation.experiment.ExperimentRunner;

/**
 * An experiment's progress on the console: a line when a run finishes, and at most every
 * {@link #QUIET_NANOS} a line on the generations done, each with the time left. The time left
 * is the only thing read from the clock, and nothing but this display sees it. Thread-safe.
 */
final class ExperimentProgress implements ExperimentRunner.Observer {
    static final long QUIET_NANOS = 30_000_000_000L;

    private final PrintWriter out;
    private final LongSupplier clock;
    private int runs;
    private int runsDone;
    private long generations;
    private long generationsDone;
    private long generationsAtStart;
    private long startedAt;
    private long lastLineAt;

    /** @param clock nanoseconds, as {@link System#nanoTime} */
    ExperimentProgress(PrintWriter out, LongSupplier clock) {
        this.out = out;
        this.clock = clock;
    }

    @Override
    public synchronized void planned(int runs, int finished, long generations, long generationsDone) {
        this.runs = runs;
        this.runsDone = finished;
        this.generations = generations;
        this.generationsDone = generationsDone;
        this.generationsAtStart = generationsDone;
        this.startedAt = clock.getAsLong();
        this.lastLineAt = startedAt;
        if (finished == runs) {
            out.printf(Locale.ROOT, "All %d runs already finished; nothing to run%n", runs);
        } else if (finished > 0 || generationsDone > 0) {
            out.printf(Locale.ROOT, "%d of %d runs already finished, %d of %d generations on disk; carrying on%n",
                    finished, runs, generationsDone, generations);
        }
        out.flush();
    }

    @Override
    public synchronized void generationDone(Experiment.Task task, int number) {
        generationsDone++;
        long now = clock.getAsLong();
        if (now - lastLineAt >= QUIET_NANOS) {
            lastLineAt = now;
            out.printf(Locale.ROOT, "  runs %d/%d done, generations %d/%d, %s%n", runsDone, runs, generationsDone,
                    generations, timeLeft(now));
            out.flush();
        }
    }

    @Override
    public synchronized void runDone(Experiment.Task task) {
        runsDone++;
        long now = clock.getAsLong();
        lastLineAt = now;
        out.printf(Locale.ROOT, "[%d/%d] %s finished; generations %d/%d, %s%n", runsDone, runs, task, generationsDone,
                generations, timeLeft(now));
        out.flush();
    }

    synchronized int runsDone() {
        return runsDone;
    }

    private String timeLeft(long now) {
        long doneHere = generationsDone - generationsAtStart;
        if (doneHere <= 0 || now <= startedAt) {
            return "time left unknown yet";
        }
        double secondsLeft = (now - startedAt) / 1e9 / doneHere * (generations - generationsDone);
        return "about " + duration(secondsLeft) + " left";
    }

    static String duration(double seconds) {
        long s = Math.round(seconds);
        if (s < 90) {
            return s + " s";
        }
        if (s < 90 * 60) {
            return Math.round(s / 60.0) + " min";
        }
        return String.format(Locale.ROOT, "%d h %02d min", s / 3600, (s % 3600) / 60);
    }
}
