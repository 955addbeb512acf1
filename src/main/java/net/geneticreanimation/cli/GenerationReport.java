package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.StringJoiner;
import java.util.concurrent.atomic.AtomicInteger;
import net.geneticreanimation.evolution.FitnessStats;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Score;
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
    private volatile int lastDone = -1;

    private final boolean record;

    GenerationReport(PrintWriter out, PrintWriter err, RunConfig config) {
        this(out, err, config, false);
    }

    /** @param record whether the run records GIFs ({@code --record}), which its resume command keeps */
    GenerationReport(PrintWriter out, PrintWriter err, RunConfig config, boolean record) {
        this.out = out;
        this.err = err;
        this.config = config;
        this.record = record;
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
                err.printf(Locale.ROOT, "\r  generation %d/%d: %d of %d %s evaluated ", number + 1,
                        config.generations(), done, toEvaluate, config.blueprint().body().plural());
                err.flush();
            }
        }
    }

    @Override
    public void generationDone(Generation generation) {
        lastDone = generation.number();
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
        if (stats.failed() > 0) {
            out.println("  broken simulations (scored " + Score.FAILED_FITNESS + "): "
                    + failedIndividuals(generation) + " of " + RunFolder.generationFileName(generation.number()));
        }
        out.flush();
    }

    /** The population indices of the failed individuals, as "#3, #7". */
    static String failedIndividuals(Generation generation) {
        StringJoiner indices = new StringJoiner(", ");
        for (int i = 0; i < generation.size(); i++) {
            if (generation.individuals().get(i).score().failed()) {
                indices.add("#" + i);
            }
        }
        return indices.toString();
    }

    /** A resumed run: generations 0..{@code number} were complete before it started. */
    void resumingAfter(int number) {
        lastDone = number;
    }

    /** After Ctrl-C: how far the run got and the exact command that continues it. */
    void stopped(RunFolder folder) {
        if (interactive) {
            synchronized (err) {
                err.print("\r\033[K");
                err.flush();
            }
        }
        out.printf(Locale.ROOT, "Stopped: %s; continue it with:%n  %s%n", safeSoFar(folder), resumeCommand(folder));
        out.flush();
    }

    /** Which generations are safely on disk. */
    String safeSoFar(RunFolder folder) {
        String done = lastDone < 0 ? "no generation is complete yet"
                : lastDone == 0 ? "generation 0 is complete" : "generations 0.." + lastDone + " are complete";
        return done + " in " + folder.directory();
    }

    /** The exact command that continues the run in {@code folder}, recording as this run does. */
    String resumeCommand(RunFolder folder) {
        return Invocation.command() + " evolve --resume " + shellWord(folder.directory().toString())
                + (record ? " --record" : "");
    }

    /** {@code text} as one word for a POSIX shell: quoted unless it holds only safe characters. */
    static String shellWord(String text) {
        return text.matches("[A-Za-z0-9_./:@%+=,-]+") ? text : "'" + text.replace("'", "'\\''") + "'";
    }

    void finished(RunFolder folder, Generation last) {
        int bestGeneration = last.number();
        out.printf(Locale.ROOT, "Best fitness %.2f %s (generation %d). Replay it with:%n  %s replay %s%n",
                last.best().fitness(), config.physics().task().unit(), bestGeneration, Invocation.command(),
                shellWord(folder.bestFile(bestGeneration).toString()));
    }
}
