package net.geneticreanimation.bench;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import net.geneticreanimation.creature.BodyDefinition;

/**
 * Everything one benchmark run measured, as a table for people and as {@code key=value} lines
 * for scripts. The ratios (overhead against the physics floor, parallel efficiency) are the
 * result; the absolute rates depend on the machine. Immutable.
 *
 * @param loadBefore the machine's load average when the run began (negative if unknown)
 * @param loadAfter  the same when it ended, this run's own threads included
 * @param solver     empty unless the solver settings were compared
 */
public record BenchReport(BenchSettings settings, int cores, String javaVersion, double loadBefore,
                          double loadAfter, EvaluationBench.Figures evaluation,
                          GenerationBench.Figures defaultGeneration, GenerationBench.Figures defaultGenerationOneThread,
                          List<GenerationBench.Figures> scaling,
                          List<SolverComparison.Figures> solver) {
    public BenchReport {
        scaling = List.copyOf(scaling);
        solver = List.copyOf(solver);
    }

    /** The human-readable table. */
    public List<String> table() {
        EvaluationBench.Figures e = evaluation;
        int threads = settings.threads();
        List<String> lines = new ArrayList<>();
        lines.add(String.format(Locale.ROOT, "bench: %d evaluations of %d steps per round, %d round%s after %d warm-up%s;"
                        + " %d thread%s on %d cores; Java %s", e.evaluations(), settings.lifespan(),
                settings.repetitions(), plural(settings.repetitions()), settings.warmups(), plural(settings.warmups()),
                threads, plural(threads), cores, javaVersion));
        BodyDefinition body = settings.blueprint().body();
        String one = body.singular();
        lines.add(String.format(Locale.ROOT, "body: %s, %d parts, %d joints; %.2f touching contacts per step on"
                + " average", body.name(), body.partCount(), body.jointCount(), e.contactsPerStep()));
        lines.add(String.format(Locale.ROOT, "physics: solver iterations %d velocity / %d position, continuous collision %s,"
                        + " sleeping off", settings.physics().velocityIterations(), settings.physics().positionIterations(),
                settings.physics().continuousCollision() ? "on" : "off"));
        if (loadBefore >= 0) {
            lines.add(String.format(Locale.ROOT, "machine load average: %.2f before, %.2f after (including this run);"
                    + " other work on the machine adds noise", loadBefore, loadAfter));
        }
        lines.add("");
        lines.add(String.format(Locale.ROOT, "%-46s %12s %12s %12s", "", "median", "min", "max"));
        lines.add(row("physics floor, open-loop (steps/s)", e.floorStepsPerSecond(), "%,.0f"));
        lines.add(row("full evaluation, 1 thread (steps/s)", e.stepsPerSecondOneThread(), "%,.0f"));
        lines.add(row("full evaluation, 1 thread (evaluations/s)", e.evaluationsPerSecondOneThread(), "%.2f"));
        lines.add(row("full evaluation, " + threads + " thread" + plural(threads) + " (evaluations/s)",
                e.evaluationsPerSecondAllThreads(), "%.2f"));
        lines.add(row("overhead against the floor (%)", e.overhead().dividedBy(0.01), "%.2f"));
        lines.add(row("speed-up on " + threads + " thread" + plural(threads), e.speedUp(), "%.3f"));
        lines.add(row("parallel efficiency (%)", e.efficiency().dividedBy(0.01), "%.1f"));
        lines.add(String.format(Locale.ROOT, "best of rounds (each genome's fastest round): overhead %.2f %%,"
                + " parallel efficiency %.1f %%", 100 * e.overheadBestOfRounds(), 100 * e.efficiencyBestOfRounds()));
        lines.add(generationRow(defaultGeneration));
        lines.add(generationRow(defaultGenerationOneThread));
        lines.add(String.format(Locale.ROOT, "%-46s %12.1f", "    parallel efficiency of a generation (%)",
                100 * generationEfficiency()));
        for (GenerationBench.Figures g : scaling) {
            lines.add(generationRow(g));
            lines.add(row("    per evaluated " + one + " (ms)", g.millisecondsPerEvaluation(), "%.3f"));
        }
        lines.add("");
        lines.add(String.format(Locale.ROOT, "allocation per evaluation: %,.0f bytes, of which %,.0f to build the world"
                + " and " + one, e.bytesPerEvaluation(), e.bytesPerWorld()));
        lines.add(String.format(Locale.ROOT, "allocation per physics step after building: %.2f bytes in a full"
                + " evaluation, %.2f bytes open-loop", e.bytesPerStepEvaluation(), e.bytesPerStepFloor()));
        lines.add(String.format(Locale.ROOT, "garbage collections while measuring evaluations: %d (full: %d)",
                e.collections(), e.fullCollections()));
        lines.add("results bit-identical on 1 and " + threads + " thread" + plural(threads) + ": "
                + (e.identicalResults() ? "yes" : "NO"));
        lines.add(String.format(Locale.ROOT, "writing a generation's files (synced to disk): %.1f ms for %d %s",
                defaultGeneration.recordMilliseconds().median(), defaultGeneration.population(), body.plural()));
        if (!scaling.isEmpty()) {
            lines.add("(the population sizes are compared at a life span of " + settings.scalingLifespan()
                    + " steps so that they fit in the run)");
        }
        if (!solver.isEmpty()) {
            lines.addAll(solverTable());
        }
        lines.add("");
        lines.add(String.format(Locale.ROOT, "result: overhead %.2f %% of the physics floor (%.2f .. %.2f; best of"
                        + " rounds %.2f), parallel efficiency %.3f (%.3f .. %.3f; best of rounds %.3f) on %d thread%s",
                100 * e.overhead().median(), 100 * e.overhead().min(), 100 * e.overhead().max(),
                100 * e.overheadBestOfRounds(), e.efficiency().median(), e.efficiency().min(), e.efficiency().max(),
                e.efficiencyBestOfRounds(), threads, plural(threads)));
        return lines;
    }

    private List<String> solverTable() {
        List<String> lines = new ArrayList<>();
        lines.add("");
        lines.add(String.format(Locale.ROOT, "jbox2d settings, 1 thread, against the configured physics (%d genomes):",
                evaluation.evaluations()));
        lines.add(String.format(Locale.ROOT, "%-28s %9s %14s %11s %11s %11s %8s %7s %6s", "variant", "evals/s",
                "speed (min-max)", "mean fit", "mean |chg|", "max |chg|", "changed", "failed", "rank r"));
        for (SolverComparison.Figures f : solver) {
            lines.add(String.format(Locale.ROOT, "%-28s %9.2f %5.2f (%.2f-%.2f) %11.1f %11.3f %11.3f %8d %7d %6.3f",
                    f.variant().name(), f.evaluationsPerSecond().median(), f.speed().median(), f.speed().min(),
                    f.speed().max(), f.meanFitness(), f.meanAbsoluteChange(), f.maxAbsoluteChange(), f.changed(),
                    f.failed(), f.rankCorrelation()));
        }
        return lines;
    }

    private String generationRow(GenerationBench.Figures g) {
        return row("generation of " + g.population() + ", " + g.lifespan() + " steps, " + g.threads() + " thread"
                + plural(g.threads()) + " (ms)", g.milliseconds(), "%.1f");
    }

    /**
     * One-thread generation time ÷ all-thread time ÷ threads, from the medians: below the
     * evaluation efficiency when the newcomers do not divide evenly among the threads.
     */
    public double generationEfficiency() {
        return defaultGenerationOneThread.milliseconds().median() / defaultGeneration.milliseconds().median()
                / settings.threads();
    }

    private static String row(String label, Spread spread, String format) {
        String f = "%-46s %12s %12s %12s";
        return String.format(Locale.ROOT, f, label, String.format(Locale.ROOT, format, spread.median()),
                String.format(Locale.ROOT, format, spread.min()), String.format(Locale.ROOT, format, spread.max()));
    }

    private static String plural(int count) {
        return count == 1 ? "" : "s";
    }

    /** The machine-readable figures, in a fixed order; fractions are fractions, not percentages. */
    public Map<String, String> keyValues() {
        EvaluationBench.Figures e = evaluation;
        Map<String, String> kv = new LinkedHashMap<>();
        BodyDefinition body = settings.blueprint().body();
        kv.put("body", body.name());
        kv.put("parts", Integer.toString(body.partCount()));
        kv.put("joints", Integer.toString(body.jointCount()));
        kv.put("contacts_per_step", format("%.3f", e.contactsPerStep()));
        kv.put("threads", Integer.toString(settings.threads()));
        kv.put("cores", Integer.toString(cores));
        kv.put("lifespan", Integer.toString(settings.lifespan()));
        kv.put("evaluations_per_round", Integer.toString(e.evaluations()));
        kv.put("repetitions", Integer.toString(settings.repetitions()));
        kv.put("load_average_before", format("%.2f", loadBefore));
        kv.put("load_average_after", format("%.2f", loadAfter));
        spread(kv, "floor_steps_per_s", e.floorStepsPerSecond(), "%.0f");
        spread(kv, "eval_steps_per_s_1", e.stepsPerSecondOneThread(), "%.0f");
        spread(kv, "evals_per_s_1", e.evaluationsPerSecondOneThread(), "%.3f");
        spread(kv, "evals_per_s_all", e.evaluationsPerSecondAllThreads(), "%.3f");
        spread(kv, "overhead", e.overhead(), "%.4f");
        spread(kv, "speedup", e.speedUp(), "%.3f");
        spread(kv, "efficiency", e.efficiency(), "%.4f");
        kv.put("overhead_best", format("%.4f", e.overheadBestOfRounds()));
        kv.put("efficiency_best", format("%.4f", e.efficiencyBestOfRounds()));
        kv.put("identical", Boolean.toString(e.identicalResults()));
        spread(kv, "generation_ms", defaultGeneration.milliseconds(), "%.1f");
        spread(kv, "generation_ms_1", defaultGenerationOneThread.milliseconds(), "%.1f");
        kv.put("generation_efficiency", format("%.4f", generationEfficiency()));
        for (GenerationBench.Figures g : scaling) {
            kv.put("generation_ms_pop_" + g.population(), format("%.1f", g.milliseconds().median()));
            kv.put("ms_per_eval_pop_" + g.population(), format("%.4f", g.millisecondsPerEvaluation().median()));
            kv.put("ms_per_eval_pop_" + g.population() + "_min", format("%.4f", g.millisecondsPerEvaluation().min()));
        }
        if (!scaling.isEmpty()) {
            kv.put("scaling_lifespan", Integer.toString(settings.scalingLifespan()));
        }
        kv.put("record_ms", format("%.2f", defaultGeneration.recordMilliseconds().median()));
        kv.put("alloc_bytes_per_eval", format("%.0f", e.bytesPerEvaluation()));
        kv.put("alloc_bytes_per_world", format("%.0f", e.bytesPerWorld()));
        kv.put("alloc_bytes_per_step", format("%.3f", e.bytesPerStepEvaluation()));
        kv.put("alloc_bytes_per_step_floor", format("%.3f", e.bytesPerStepFloor()));
        kv.put("gc_count", Long.toString(e.collections()));
        kv.put("gc_full_count", Long.toString(e.fullCollections()));
        for (SolverComparison.Figures f : solver) {
            String key = "solver_" + f.variant().name().replaceAll("[^A-Za-z0-9]+", "_").replaceAll("_$", "");
            kv.put(key + "_speed", format("%.3f", f.speed().median()));
            kv.put(key + "_mean_abs_change_px", format("%.4f", f.meanAbsoluteChange()));
            kv.put(key + "_changed", Integer.toString(f.changed()));
            kv.put(key + "_rank_correlation", format("%.4f", f.rankCorrelation()));
        }
        return kv;
    }

    private static void spread(Map<String, String> kv, String key, Spread spread, String format) {
        kv.put(key, format(format, spread.median()));
        kv.put(key + "_min", format(format, spread.min()));
        kv.put(key + "_max", format(format, spread.max()));
    }

    private static String format(String format, double value) {
        return String.format(Locale.ROOT, format, value);
    }
}
