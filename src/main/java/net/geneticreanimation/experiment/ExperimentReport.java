package net.geneticreanimation.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.sim.Gait;
import net.geneticreanimation.sim.Task;

/**
 * The numbers and text of an experiment's report, from its finished runs: per arm the final
 * best fitness (median, interquartile range, min, max), the share of runs in which an animal broke
 * the simulation, each arm against the first (Mann–Whitney U p-value, Holm-adjusted across the
 * arms, and the Vargha–Delaney A effect size), and the gaits of the final bests. Holds no
 * clock or path of this machine, so the same runs give the same bytes anywhere. Immutable.
 */
public final class ExperimentReport {
    /** The picture of best fitness per generation that {@link #markdown} shows, beside report.md. */
    public static final String BEST_FITNESS_CHART = "best-fitness.png";
    public static final String MARKDOWN = "report.md";
    public static final String SUMMARY = "summary.csv";
    public static final String RUNS = "runs.csv";
    /** The significance level the report marks differences at, after Holm's adjustment. */
    public static final double ALPHA = 0.05;

    private final Experiment experiment;
    private final List<ArmResult> arms;
    private final double[] p;
    private final double[] holm;
    private final double[] a;
    /** The gaits the report counts: walking and hopping only when some arm's body has feet. */
    private final List<String> gaits;
    /** Each arm's task: its fitness's unit; an arm of another task than the first is not compared with it. */
    private final List<Task> tasks;

    public ExperimentReport(Experiment experiment, List<ArmResult> arms) {
        this.experiment = experiment;
        this.arms = List.copyOf(arms);
        // The body is the arm's, whatever the seed.
        gaits = Gait.names(arms.stream().anyMatch(arm -> Gait.legged(experiment.config(
                new Experiment.Task(arm.arm(), experiment.seeds().first())).blueprint().body())));
        tasks = arms.stream().map(arm -> experiment.config(new Experiment.Task(arm.arm(), experiment.seeds().first()))
                .physics().task()).toList();
        p = new double[arms.size()];
        a = new double[arms.size()];
        double[] baseline = arms.get(0).finalBests();
        for (int i = 0; i < arms.size(); i++) {
            double[] values = arms.get(i).finalBests();
            boolean compared = i > 0 && tasks.get(i) == tasks.get(0);
            p[i] = compared ? Statistics.mannWhitneyP(values, baseline) : Double.NaN;
            a[i] = compared ? Statistics.varghaDelaneyA(values, baseline) : Double.NaN;
        }
        holm = Statistics.holm(p);
    }

    public List<ArmResult> arms() {
        return arms;
    }

    /** Arm {@code i} against the first: two-sided Mann–Whitney U p-value (NaN for the first). */
    public double pValue(int i) {
        return p[i];
    }

    /** That p-value after Holm's adjustment over every arm compared with the first. */
    public double holmP(int i) {
        return holm[i];
    }

    /** The chance that a run of arm {@code i} ends better than a run of the first (Vargha–Delaney A). */
    public double effect(int i) {
        return a[i];
    }

    /** Arm {@code i}'s task, whose unit its fitness is in. */
    public Task task(int i) {
        return tasks.get(i);
    }

    /** Whether the arms' tasks differ, so their fitnesses are in different units. */
    public boolean mixedTasks() {
        return tasks.stream().distinct().count() > 1;
    }

    /** The unit of every arm's fitness, or null when the arms' tasks differ. */
    public String unit() {
        return mixedTasks() ? null : tasks.get(0).unit();
    }

    /** How many runs have finished, of how many in all. */
    public int finished() {
        return arms.stream().mapToInt(r -> r.runs().size()).sum();
    }

    public int expected() {
        return arms.stream().mapToInt(ArmResult::expected).sum();
    }

    /** report.md. */
    public String markdown() {
        StringBuilder md = new StringBuilder();
        md.append("# Experiment ").append(experiment.file().getFileName()).append("\n\n");
        md.append(String.format(Locale.ROOT, "Seeds %s, %d generations per run, %d arm%s; %d of %d runs finished%s.%n%n",
                experiment.seeds(), experiment.generations(), arms.size(), arms.size() == 1 ? "" : "s", finished(),
                expected(), finished() < expected() ? " (the others are left out of everything below)" : ""));
        boolean mixed = mixedTasks();
        md.append(mixed ? "| arm | settings changed | task (fitness unit) | runs finished |\n| --- | --- | --- | --- |\n"
                : "| arm | settings changed | runs finished |\n| --- | --- | --- |\n");
        for (int i = 0; i < arms.size(); i++) {
            ArmResult arm = arms.get(i);
            md.append("| ").append(arm.arm().name()).append(" | ").append(arm.arm().describe().replace("|", "\\|"))
                    .append(" | ");
            if (mixed) {
                md.append(tasks.get(i).key()).append(" (").append(tasks.get(i).unit()).append(") | ");
            }
            md.append(arm.runs().size()).append(" of ").append(arm.expected()).append(" |\n");
        }
        md.append("\n## Best fitness per generation\n\n");
        md.append("The median over the runs of each arm of the best fitness of each generation, with the band "
                + "from the 25th to the 75th percentile.\n\n");
        md.append("![best fitness per generation](").append(BEST_FITNESS_CHART).append(")\n\n");
        md.append("## Final best fitness\n\n");
        md.append("The best fitness of the last generation of each run, ").append(mixed ? "in each arm's task's unit"
                + " (above)" : unit()).append(" (percentiles interpolate linearly, as "
                + "R's default). \"Runs with a failed animal\": runs in which at least one animal broke the "
                + "simulation in any generation.\n\n");
        md.append("| arm | median | IQR (25th-75th) | min | max | runs with a failed animal |\n"
                + "| --- | --- | --- | --- | --- | --- |\n");
        for (ArmResult arm : arms) {
            double[] v = arm.finalBests();
            md.append("| ").append(arm.arm().name()).append(" | ").append(number(Statistics.median(v))).append(" | ")
                    .append(number(Statistics.percentile(v, 25))).append(" - ")
                    .append(number(Statistics.percentile(v, 75))).append(" | ").append(number(min(v))).append(" | ")
                    .append(number(max(v))).append(" | ").append(share(arm.failedShare())).append(" |\n");
        }
        if (arms.size() > 1) {
            md.append("\n## Each arm against ").append(arms.get(0).arm().name()).append("\n\n");
            long comparisons = java.util.Arrays.stream(p).filter(v -> !Double.isNaN(v)).count();
            if (mixed) {
                md.append("Only the arms of the first arm's task (").append(tasks.get(0).key()).append(") are compared"
                        + " with it: the others' fitness is in another unit (n/a below).\n\n");
            }
            md.append("Final best fitness compared with the first arm: the two-sided Mann-Whitney U test (exact "
                    + "for at most 50 runs in all without ties, else the normal approximation), its p-value "
                    + "adjusted by Holm's method over the " + comparisons + " comparison"
                    + (comparisons == 1 ? "" : "s") + " with finished runs, and the Vargha-Delaney A: the chance that a run of the arm "
                    + "ends better than a run of " + arms.get(0).arm().name() + " (0.5: no difference; 0.56, 0.64, "
                    + "0.71 and their mirrors: small, medium, large). Significant: Holm-adjusted p < "
                    + ALPHA + ".\n\n");
            md.append("| arm | p | Holm-adjusted p | A | effect | significant |\n| --- | --- | --- | --- | --- | --- |\n");
            for (int i = 1; i < arms.size(); i++) {
                md.append("| ").append(arms.get(i).arm().name()).append(" | ").append(pText(p[i])).append(" | ")
                        .append(pText(holm[i])).append(" | ").append(fixed(a[i], 2)).append(" | ")
                        .append(Statistics.effectName(a[i])).append(" | ").append(significance(i)).append(" |\n");
            }
        }
        md.append("\n## Gaits of the final bests\n\n");
        md.append("Each run's last best animal replayed and named by its motion (see docs/model.md).\n\n");
        md.append("| arm | ").append(String.join(" | ", gaits)).append(" |\n| ---");
        gaits.forEach(g -> md.append(" | ---"));
        md.append(" |\n");
        for (ArmResult arm : arms) {
            md.append("| ").append(arm.arm().name());
            for (String gait : gaits) {
                md.append(" | ").append(arm.gaitCount(gait));
            }
            md.append(" |\n");
        }
        return md.toString();
    }

    /** summary.csv: one line per arm. */
    public String summaryCsv() {
        StringBuilder csv = new StringBuilder("arm,runs,expected_runs,median,q1,q3,min,max,failed_share,"
                + "p_value,holm_p_value,vargha_delaney_a");
        gaits.forEach(g -> csv.append(',').append(g.replace('-', '_')));
        csv.append('\n');
        for (int i = 0; i < arms.size(); i++) {
            ArmResult arm = arms.get(i);
            double[] v = arm.finalBests();
            csv.append(arm.arm().name()).append(',').append(arm.runs().size()).append(',').append(arm.expected());
            for (double value : new double[] {Statistics.median(v), Statistics.percentile(v, 25),
                    Statistics.percentile(v, 75), min(v), max(v), arm.failedShare(), p[i], holm[i], a[i]}) {
                csv.append(',').append(Double.isNaN(value) ? "" : Double.toString(value));
            }
            for (String gait : gaits) {
                csv.append(',').append(arm.gaitCount(gait));
            }
            csv.append('\n');
        }
        return csv.toString();
    }

    /** runs.csv: one line per finished run. */
    public String runsCsv() {
        StringBuilder csv = new StringBuilder("arm,seed,generations,final_best,final_mean,failed_worms,gait\n");
        for (ArmResult arm : arms) {
            for (RunResult run : arm.runs()) {
                csv.append(arm.arm().name()).append(',').append(run.task().seed()).append(',')
                        .append(run.rows().size()).append(',').append(run.finalBest()).append(',')
                        .append(run.finalMean()).append(',').append(run.failedWorms()).append(',')
                        .append(run.gait()).append('\n');
            }
        }
        return csv.toString();
    }

    /** The median and quartiles of best fitness per generation of each arm, for the chart. */
    public List<Band> bands() {
        List<Band> bands = new ArrayList<>();
        for (int i = 0; i < arms.size(); i++) {
            ArmResult arm = arms.get(i);
            String unit = mixedTasks() ? ", " + tasks.get(i).unit() : "";
            if (arm.runs().isEmpty()) {
                continue;
            }
            int generations = experiment.generations();
            double[] median = new double[generations];
            double[] low = new double[generations];
            double[] high = new double[generations];
            for (int g = 0; g < generations; g++) {
                double[] bests = arm.bests(g);
                median[g] = Statistics.median(bests);
                low[g] = Statistics.percentile(bests, 25);
                high[g] = Statistics.percentile(bests, 75);
            }
            bands.add(new Band(arm.arm().name() + " (" + arm.runs().size() + unit + ")", median, low, high));
        }
        return List.copyOf(bands);
    }

    /** One arm's median and interquartile band per generation. */
    public record Band(String name, double[] median, double[] low, double[] high) {
        public Band {
            median = median.clone();
            low = low.clone();
            high = high.clone();
        }

        @Override
        public double[] median() {
            return median.clone();
        }

        @Override
        public double[] low() {
            return low.clone();
        }

        @Override
        public double[] high() {
            return high.clone();
        }
    }

    private String significance(int i) {
        if (Double.isNaN(holm[i])) {
            return "n/a";
        }
        if (holm[i] >= ALPHA) {
            return "no";
        }
        return a[i] > 0.5 ? "yes, better" : "yes, worse";
    }

    private static double min(double[] v) {
        return java.util.Arrays.stream(v).min().orElse(Double.NaN);
    }

    private static double max(double[] v) {
        return java.util.Arrays.stream(v).max().orElse(Double.NaN);
    }

    private static String number(double value) {
        return fixed(value, 1);
    }

    private static String fixed(double value, int decimals) {
        return Double.isNaN(value) ? "n/a" : String.format(Locale.ROOT, "%." + decimals + "f", value);
    }

    private static String share(double value) {
        return Double.isNaN(value) ? "n/a" : String.format(Locale.ROOT, "%.0f%%", 100 * value);
    }

    private static String pText(double value) {
        if (Double.isNaN(value)) {
            return "n/a";
        }
        return value < 0.0001 ? "< 0.0001" : String.format(Locale.ROOT, "%.4f", value);
    }
}
