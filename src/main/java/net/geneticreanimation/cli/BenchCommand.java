package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import net.geneticreanimation.bench.Bench;
import net.geneticreanimation.bench.BenchReport;
import net.geneticreanimation.bench.BenchSettings;
import net.geneticreanimation.bench.BodyComparison;
import net.geneticreanimation.bench.EvaluationBench;
import net.geneticreanimation.bench.ExperimentBench;
import net.geneticreanimation.bench.MemoryCounters;
import net.geneticreanimation.bench.SearchOverheadBench;
import net.geneticreanimation.bench.Spread;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.SettingsFile;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code bench}: how fast evaluation runs next to the physics floor, and how it scales over cores. */
@Command(name = "bench",
        description = {"Measure evaluation speed against the physics floor (the same worlds "
                + "stepped open-loop, with no brain), the parallel speed-up, whole generations, "
                + "allocation and collections, for the configured animal (the original worm by default) "
                + "or the --body given.",
                "With several --body options or --every-body, the evaluations of each body side by side instead: "
                + "parts, joints, contacts per step, evaluations/s, the floor and the overhead.",
                "Prints a table, then key=value lines: medians over the rounds, with min and max. "
                + "See docs/performance.md."})
public final class BenchCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @CommandLine.Mixin
    ConfigOption config;

    @Option(names = "--joint", paramLabel = "KIND", completionCandidates = JointKind.Keys.class,
            description = "The joint to measure, overriding the configured one: one of ${COMPLETION-CANDIDATES}.")
    String joint;

    @Option(names = "--terrain", paramLabel = "TERRAIN",
            description = "The terrain to measure on, overriding the configured one: a shipped terrain or a terrain file.")
    String terrain;

    @Option(names = "--task", paramLabel = "TASK", description = "The task to score by, overriding the configured one"
            + " (distance, jump, climb, follow, distance-per-energy): what the task's tally costs.")
    String task;

    @Option(names = "--medium", paramLabel = "MEDIUM", description = "Measure in air or water, overriding the configured medium.")
    String medium;

    @Option(names = "--body", paramLabel = "BODY",
            description = "The animal to measure, overriding the configured one: a shipped body ("
                    + "${COMPLETION-CANDIDATES}) or a body file. Give it more than once to compare bodies.",
            completionCandidates = ShippedBodies.class)
    List<String> bodies = List.of();

    @Option(names = "--every-body", description = "Compare every shipped body, side by side.")
    boolean everyBody;

    @Option(names = "--lifespan", paramLabel = "STEPS",
            description = "Steps per evaluation (default: the configured life span, 4000 built in).")
    Integer lifespan;

    @Option(names = "--repetitions", paramLabel = "N", defaultValue = "5",
            description = "Measured rounds; figures are medians over them (default: ${DEFAULT-VALUE}).")
    int repetitions;

    @Option(names = "--warmups", paramLabel = "N", defaultValue = "1",
            description = "Unmeasured rounds first, so the JIT compiles the hot code (default: ${DEFAULT-VALUE}).")
    int warmups;

    @CommandLine.Mixin
    ThreadsOption threads;

    @Option(names = "--genomes", paramLabel = "N",
            description = "Random genomes evaluated per round (default: " + GENOMES_PER_THREAD
                    + " per thread, so that the threads finish together).")
    Integer genomes;

    @Option(names = "--seed", paramLabel = "SEED", defaultValue = "1",
            description = "Seed of the random genomes and of the timed generations (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--genomes-from", paramLabel = "FILE",
            description = "Evaluate the genomes of this population or genome file (for example evolved animals) instead of random ones.")
    Path genomesFrom;

    @Option(names = "--scaling-lifespan", paramLabel = "STEPS", defaultValue = "250",
            description = "Steps per evaluation when comparing populations of 10, 100 and 1000 (default: ${DEFAULT-VALUE}).")
    int scalingLifespan;

    @Option(names = "--no-scaling", description = "Skip the comparison of population sizes.")
    boolean noScaling;

    @Option(names = "--compare-solver",
            description = "Also compare jbox2d settings (solver iterations, continuous collision, sleeping) for speed and fitness.")
    boolean compareSolver;

    @Option(names = "--experiment", description = "Instead, measure how much faster an experiment's runs go "
            + "--threads at once (one evaluation thread each) than one at a time: --experiment-runs runs of "
            + "--experiment-generations generations, the configured population and life span.")
    boolean experiment;

    @Option(names = "--search", description = "Instead, measure in one run of --search-generations generations of the "
            + "configured algorithm (--config, or --algorithm) and population how long breeding takes against "
            + "evaluating: search.breed_over_evaluate.")
    boolean search;

    @Option(names = "--tasks", description = "Instead, measure in one run what each task's fitness costs against"
            + " an evaluation: the same genomes evaluated under every task (climb on its own terrain unless one is"
            + " given), and each task's tally alone fed the bodies of those lives: task.T.tally_over_evaluation.")
    boolean tasks;

    @Option(names = "--search-generations", paramLabel = "N", defaultValue = "20",
            description = "Generations of the run with --search (default: ${DEFAULT-VALUE}).")
    int searchGenerations;

    @Option(names = "--algorithm", paramLabel = "NAME",
            description = "With --search: the algorithm setting to time, over the configured one.")
    String algorithm;

    @Option(names = "--experiment-runs", paramLabel = "N", defaultValue = "4",
            description = "Runs per round with --experiment (default: ${DEFAULT-VALUE}).")
    int experimentRuns;

    @Option(names = "--experiment-generations", paramLabel = "N", defaultValue = "5",
            description = "Generations per run with --experiment (default: ${DEFAULT-VALUE}).")
    int experimentGenerations;

    /** Enough evaluations per thread that the last one to finish hardly leaves the others idle. */
    private static final int GENOMES_PER_THREAD = 12;

    @Override
    public Integer call() throws Exception {
        if (experiment) {
            return experimentSpeedUp();
        }
        if (search) {
            return searchOverhead();
        }
        if (tasks) {
            return taskCosts();
        }
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<String> compared = everyBody ? BodyFile.SHIPPED : bodies;
        if (everyBody && !bodies.isEmpty()) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--every-body and --body do not go together");
        }
        if (compared.size() > 1) {
            return compareBodies(compared, out, err);
        }
        BenchSettings settings = settings(compared.isEmpty() ? null : compared.get(0));
        BenchReport report = new Bench(settings, step -> {
            err.println("  " + step);
            err.flush();
        }).run(compareSolver);
        report.table().forEach(out::println);
        out.println();
        for (Map.Entry<String, String> entry : report.keyValues().entrySet()) {
            out.println(entry.getKey() + "=" + entry.getValue());
        }
        return ExitCode.OK;
    }

    private int compareBodies(List<String> names, PrintWriter out, PrintWriter err) throws Exception {
        if (genomesFrom != null) {
            throw new CommandLine.ParameterException(spec.commandLine(),
                    "--genomes-from fits one body: give one --body with it");
        }
        if (compareSolver) {
            throw new CommandLine.ParameterException(spec.commandLine(),
                    "--compare-solver measures one body: give one --body with it");
        }
        List<BenchSettings> settings = new ArrayList<>();
        for (String name : names) {
            settings.add(settings(name));
        }
        BodyComparison comparison = BodyComparison.measure(settings, step -> {
            err.println("  " + step);
            err.flush();
        });
        comparison.table().forEach(out::println);
        out.println();
        for (Map.Entry<String, String> entry : comparison.keyValues().entrySet()) {
            out.println(entry.getKey() + "=" + entry.getValue());
        }
        return ExitCode.OK;
    }

    /** The benchmark's settings for {@code body} (null: the configured one). */
    private BenchSettings settings(String body) throws Exception {
        requireInRange("--repetitions", repetitions, 1, 1000);
        requireInRange("--warmups", warmups, 0, 1000);
        requireInRange("--scaling-lifespan", scalingLifespan, 1, RunConfig.MAX_LIFESPAN);
        int threadCount = threads.count();
        int genomeCount = genomes == null ? GENOMES_PER_THREAD * threadCount : genomes;
        requireInRange("--genomes", genomeCount, 1, 100_000);
        SettingValues options = joint == null ? SettingValues.empty()
                : SettingValues.empty().with(Setting.JOINT, joint, "--joint");
        if (body != null) {
            options = options.with(Setting.BODY, body, "--body");
        }
        if (terrain != null) {
            options = options.with(Setting.TERRAIN, terrain, "--terrain");
        }
        if (medium != null) {
            options = options.with(Setting.MEDIUM, medium, "--medium");
        }
        if (task != null) {
            options = options.with(Setting.TASK, task, "--task");
        }
        RunConfig run = RunConfig.layered(SettingsFile.defaults(), config.files(), options);
        int steps = lifespan == null ? run.lifespan() : lifespan;
        requireInRange("--lifespan", steps, 1, RunConfig.MAX_LIFESPAN);
        List<Genome> sample = genomesFrom != null
                ? PopulationFile.read(genomesFrom, run).stream().map(PopulationFile.Entry::genome).toList()
                : EvaluationBench.sampleGenomes(genomeCount, seed, run.blueprint());
        return new BenchSettings(run.physics(), run.blueprint(), run.ga(), steps, sample, seed, warmups, repetitions,
                threadCount, scalingLifespan, noScaling ? List.of() : BenchSettings.DEFAULT_SCALING_POPULATIONS);
    }

    private int taskCosts() throws Exception {
        if (task != null || bodies.size() > 1 || everyBody || compareSolver) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--tasks measures every task of one body: it"
                    + " takes no --task, --every-body, --compare-solver or second --body");
        }
        List<net.geneticreanimation.bench.TaskCostBench.Setup> setups = new ArrayList<>();
        BenchSettings first = null;
        for (net.geneticreanimation.sim.Task each : net.geneticreanimation.sim.Task.ALL) {
            task = each.key();
            BenchSettings settings = settings(bodies.isEmpty() ? null : bodies.get(0));
            first = first == null ? settings : first;
            setups.add(new net.geneticreanimation.bench.TaskCostBench.Setup(each, settings.physics()));
        }
        task = null;
        PrintWriter out = spec.commandLine().getOut();
        spec.commandLine().getErr().printf(Locale.ROOT, "  %d genomes x %d steps under %d tasks, %d round%s and %d"
                        + " warm-up%s each%n", first.genomes().size(), first.lifespan(), setups.size(), repetitions,
                repetitions == 1 ? "" : "s", warmups, warmups == 1 ? "" : "s");
        List<net.geneticreanimation.bench.TaskCostBench.Row> rows = net.geneticreanimation.bench.TaskCostBench.measure(
                setups, first.blueprint(), first.lifespan(), first.genomes(), warmups, repetitions);
        net.geneticreanimation.bench.TaskCostBench.table(rows).forEach(out::println);
        out.println();
        for (Map.Entry<String, String> entry : net.geneticreanimation.bench.TaskCostBench.keyValues(rows).entrySet()) {
            out.println(entry.getKey() + "=" + entry.getValue());
        }
        return ExitCode.OK;
    }

    private int searchOverhead() throws Exception {
        requireInRange("--search-generations", searchGenerations, 2, RunConfig.MAX_GENERATIONS);
        SettingValues options = SettingValues.empty().with(Setting.GENERATIONS, Integer.toString(searchGenerations),
                "--search-generations");
        if (algorithm != null) {
            options = options.with(Setting.ALGORITHM, algorithm, "--algorithm");
        }
        if (lifespan != null) {
            options = options.with(Setting.LIFESPAN, Integer.toString(lifespan), "--lifespan");
        }
        RunConfig run = RunConfig.layered(SettingsFile.defaults(), config.files(), options);
        SearchOverheadBench.Figures figures = SearchOverheadBench.measure(run, threads.count());
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "%s, population %d, %d generations timed: breeding %.4f ms, evaluating %.1f ms per "
                + "generation (medians): breeding is %.4f %% of evaluating%n", figures.algorithm(), figures.population(),
                figures.generations() - 1, figures.breedNanos() / 1e6, figures.evaluateNanos() / 1e6,
                100 * figures.ratio());
        for (Map.Entry<String, String> entry : figures.keyValues().entrySet()) {
            out.println(entry.getKey() + "=" + entry.getValue());
        }
        return ExitCode.OK;
    }

    private int experimentSpeedUp() throws Exception {
        requireInRange("--repetitions", repetitions, 1, 1000);
        requireInRange("--warmups", warmups, 0, 1000);
        requireInRange("--experiment-runs", experimentRuns, 1, 10_000);
        requireInRange("--experiment-generations", experimentGenerations, 1, RunConfig.MAX_GENERATIONS);
        int jobs = threads.count();
        SettingValues base = SettingsFile.defaults();
        if (config.file().isPresent()) {
            base = base.overriddenBy(SettingsFile.read(config.file().get()));
        }
        if (lifespan != null) {
            base = base.with(Setting.LIFESPAN, Integer.toString(lifespan), "--lifespan");
        }
        RunConfig.from(base);
        PrintWriter out = spec.commandLine().getOut();
        spec.commandLine().getErr().printf(Locale.ROOT, "  %d round%s of %d runs x %d generations, one at a time "
                        + "and %d at once%n", warmups + repetitions, warmups + repetitions == 1 ? "" : "s",
                experimentRuns, experimentGenerations, jobs);
        ExperimentBench.Figures figures = ExperimentBench.run(base, experimentRuns, experimentGenerations, jobs,
                warmups, repetitions);
        out.printf(Locale.ROOT, "experiment of %d runs x %d generations: one at a time %.1f s, %d at once %.1f s "
                        + "(medians of %d rounds): speed-up %.2f, %.0f%% of the ideal %d%n", figures.runs(),
                figures.generations(), figures.oneAtATimeSeconds().median(), jobs, figures.atOnceSeconds().median(),
                repetitions, figures.speedUp(), 100 * figures.efficiency(), jobs);
        out.printf(Locale.ROOT, "CPU time: one at a time %.1f s, %d at once %.1f s: CPU efficiency %.3f (1: running "
                        + "together costs the runs nothing); load average %.1f%n",
                figures.oneAtATimeCpuSeconds().median(), jobs, figures.atOnceCpuSeconds().median(),
                figures.cpuEfficiency(), MemoryCounters.systemLoadAverage());
        out.println();
        out.println("experiment.runs=" + figures.runs());
        out.println("experiment.generations=" + figures.generations());
        out.println("experiment.jobs=" + jobs);
        Spread single = figures.oneAtATimeSeconds();
        Spread parallel = figures.atOnceSeconds();
        out.printf(Locale.ROOT, "experiment.one_at_a_time_seconds=%.2f (min %.2f, max %.2f)%n", single.median(),
                single.min(), single.max());
        out.printf(Locale.ROOT, "experiment.at_once_seconds=%.2f (min %.2f, max %.2f)%n", parallel.median(),
                parallel.min(), parallel.max());
        out.printf(Locale.ROOT, "experiment.speed_up=%.3f%n", figures.speedUp());
        out.printf(Locale.ROOT, "experiment.efficiency=%.3f%n", figures.efficiency());
        out.printf(Locale.ROOT, "experiment.cpu_efficiency=%.3f%n", figures.cpuEfficiency());
        out.printf(Locale.ROOT, "experiment.load_average=%.2f%n", MemoryCounters.systemLoadAverage());
        return ExitCode.OK;
    }

    /** The shipped bodies' names, for picocli's help. */
    static final class ShippedBodies implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            return BodyFile.SHIPPED.iterator();
        }
    }

    private void requireInRange(String option, int value, int min, int max) {
        if (value < min || value > max) {
            throw new CommandLine.ParameterException(spec.commandLine(),
                    option + " must be in " + min + ".." + max + ", was " + value);
        }
    }
}
