package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicInteger;
import net.geneticreanimation.evolution.FitnessStats;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.run.EvolutionRun;

/**
 * What {@code evolve} prints: one line per generation on standard output (min, mean, max,
 * failed, evaluations per second) and, when a terminal is attached, a progress line on
 * standard error that the next line overwrites. Timings are shown only here, never written
 * to the run folder.
 */
final class GenerationReport implements EvolutionRun.Observer {
    private final PrintWriter out;
    private final PrintWriter err;
    private final RunConfig config;
    private final boolean interactive = System.console() != null;
    private final AtomicInteger lastShown = new AtomicInteger(-1);
    private long generationStart;
    private int toEvaluate;
    private int number;

    GenerationReport(PrintWriter out, PrintWriter err, RunConfig config) {
        this.out = out;
        this.err = err;
        this.config = config;
    }

    @Override
    public void generationStarted(int generationNumber, int evaluations) {
        this.number = generationNumber;
        this.toEvaluate = evaluations;
        this.generationStart = System.nanoTime();
        lastShown.set(-1);
    }

    @Override
    public void evaluated(int done) {
        if (interactive && done > lastShown.get()) {
            lastShown.set(done);
            synchronized (err) {
                err.printf(Locale.ROOT, "\r  generation %d/%d: %d of %d worms evaluated ", number + 1,
                        config.generations(), done, toEvaluate);
                err.flush();
            }
        }
    }

    @Override
    public void generationDone(Generation generation) {
        double seconds = (System.nanoTime() - generationStart) / 1e9;
        double rate = toEvaluate / Math.max(seconds, 1e-9);
        FitnessStats stats = generation.stats();
        if (interactive) {
            synchronized (err) {
                err.print("\r\033[K");
                err.flush();
            }
        }
        out.printf(Locale.ROOT, "generation %4d  min %10.2f  mean %10.2f  max %10.2f  failed %d  %7.1f evals/s%n",
                generation.number(), stats.min(), stats.mean(), stats.max(), stats.failed(), rate);
        out.flush();
    }

    void finished(RunFolder folder, Generation last) {
        int bestGeneration = last.number();
        out.printf(Locale.ROOT, "Best fitness %.2f px (generation %d). Replay it with:%n  genetic-reanimation replay %s%n",
                last.best().fitness(), bestGeneration, folder.bestFile(bestGeneration));
    }
}
