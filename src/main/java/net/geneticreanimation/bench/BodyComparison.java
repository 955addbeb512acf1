package net.geneticreanimation.bench;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import net.geneticreanimation.creature.BodyDefinition;

/**
 * The evaluation benchmark of several bodies side by side, one row each: its size (parts,
 * joints), how many contacts the solver holds per step, and what an evaluation costs, against
 * its own physics floor. It shows how cost grows with parts and contacts. Immutable.
 *
 * @param loadBefore the machine's load average when the measurements began (negative if unknown)
 * @param loadAfter  the same when they ended
 */
public record BodyComparison(List<Row> rows, int lifespan, int repetitions, int threads, double loadBefore,
                             double loadAfter) {
    public BodyComparison {
        rows = List.copyOf(rows);
    }

    /** One body's figures. */
    public record Row(BodyDefinition body, EvaluationBench.Figures figures) {
    }

    /** Measures each of {@code settings} (one per body) with the evaluation benchmark alone. */
    public static BodyComparison measure(List<BenchSettings> settings, java.util.function.Consumer<String> progress)
            throws InterruptedException {
        double loadBefore = MemoryCounters.systemLoadAverage();
        List<Row> rows = new ArrayList<>();
        for (BenchSettings one : settings) {
            BodyDefinition body = one.blueprint().body();
            progress.accept("body " + body.name());
            rows.add(new Row(body, new EvaluationBench(one, step -> progress.accept(body.name() + ": " + step)).run()));
        }
        BenchSettings first = settings.get(0);
        return new BodyComparison(rows, first.lifespan(), first.repetitions(), first.threads(), loadBefore,
                MemoryCounters.systemLoadAverage());
    }

    /** The table for people: one line per body, medians over the rounds. */
    public List<String> table() {
        List<String> lines = new ArrayList<>();
        lines.add(String.format(Locale.ROOT, "bench per body: %d steps per evaluation, %d round%s, %d thread%s;"
                + " load average %.2f before, %.2f after", lifespan, repetitions, repetitions == 1 ? "" : "s",
                threads, threads == 1 ? "" : "s", loadBefore, loadAfter));
        lines.add("");
        lines.add(String.format(Locale.ROOT, "%-16s %5s %6s %9s %12s %12s %13s %9s %9s %9s", "body", "parts",
                "joints", "contacts", "evals/s, 1", "evals/s, " + threads, "floor steps/s", "overhead",
                "best", "identical"));
        for (Row row : rows) {
            EvaluationBench.Figures e = row.figures();
            lines.add(String.format(Locale.ROOT, "%-16s %5d %6d %9.2f %12.2f %12.2f %,13.0f %8.2f%% %8.2f%% %9s",
                    row.body().name(), row.body().partCount(), row.body().jointCount(), e.contactsPerStep(),
                    e.evaluationsPerSecondOneThread().median(), e.evaluationsPerSecondAllThreads().median(),
                    e.floorStepsPerSecond().median(), 100 * e.overhead().median(), 100 * e.overheadBestOfRounds(),
                    e.identicalResults() ? "yes" : "NO"));
        }
        lines.add("");
        lines.add("contacts: touching contacts per step, on average (parts on the ground, the wall and each other);"
                + " overhead: against the body's own physics floor, median of rounds and best of rounds");
        return lines;
    }

    /** The figures as key=value lines, {@code body.NAME.KEY}, fractions as fractions. */
    public Map<String, String> keyValues() {
        Map<String, String> kv = new LinkedHashMap<>();
        kv.put("lifespan", Integer.toString(lifespan));
        kv.put("repetitions", Integer.toString(repetitions));
        kv.put("threads", Integer.toString(threads));
        kv.put("load_average_before", String.format(Locale.ROOT, "%.2f", loadBefore));
        kv.put("load_average_after", String.format(Locale.ROOT, "%.2f", loadAfter));
        for (Row row : rows) {
            EvaluationBench.Figures e = row.figures();
            String key = "body." + row.body().name() + ".";
            kv.put(key + "parts", Integer.toString(row.body().partCount()));
            kv.put(key + "joints", Integer.toString(row.body().jointCount()));
            kv.put(key + "contacts_per_step", String.format(Locale.ROOT, "%.3f", e.contactsPerStep()));
            kv.put(key + "evals_per_s_1", String.format(Locale.ROOT, "%.3f", e.evaluationsPerSecondOneThread().median()));
            kv.put(key + "evals_per_s_all", String.format(Locale.ROOT, "%.3f",
                    e.evaluationsPerSecondAllThreads().median()));
            kv.put(key + "floor_steps_per_s", String.format(Locale.ROOT, "%.0f", e.floorStepsPerSecond().median()));
            kv.put(key + "overhead", String.format(Locale.ROOT, "%.4f", e.overhead().median()));
            kv.put(key + "overhead_best", String.format(Locale.ROOT, "%.4f", e.overheadBestOfRounds()));
            kv.put(key + "identical", Boolean.toString(e.identicalResults()));
        }
        return kv;
    }
}
