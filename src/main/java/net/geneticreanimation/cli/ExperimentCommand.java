package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import net.geneticreanimation.experiment.Arm;
import net.geneticreanimation.experiment.Experiment;
import net.geneticreanimation.experiment.ExperimentFile;
import net.geneticreanimation.experiment.ExperimentRunner;
import net.geneticreanimation.experiment.Seeds;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.ParallelEvaluator;
import picocli.CommandLine;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code experiment}: every arm of an experiment file over many seeds, its cluster tasks, its report. */
@Command(name = "experiment",
        description = {"Run an experiment: every arm (a name and the settings it changes) of FILE once per seed, each "
                + "run an ordinary run folder DIR/<arm>/seed-<s>, several runs at once with one evaluation thread "
                + "each. Run it again on the same DIR to continue: finished runs are skipped, cut-short ones resumed "
                + "(they end byte-identical to uninterrupted runs). The file format is in docs/experiments.md.",
                "With --tasks, print one self-contained command per run instead (for a Slurm array job or GNU "
                        + "Parallel); with --report, write DIR/report.md, DIR/summary.csv, DIR/runs.csv and charts "
                        + "from whatever runs have finished."})
public final class ExperimentCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Parameters(paramLabel = "FILE", description = "The experiment file (see config/example-experiment.properties).")
    Path file;

    @Option(names = "--out", paramLabel = "DIR", required = true, description = "The experiment's folder.")
    Path out;

    @Option(names = "--seeds", paramLabel = "A-B", description = "Run these seeds instead of the file's (A-B or one seed).")
    String seeds;

    @Option(names = "--generations", paramLabel = "N", description = "Run N generations instead of the file's.")
    Integer generations;

    @Option(names = "--arm", paramLabel = "NAME", description = "Run (or list tasks of) this arm only.")
    String arm;

    @Option(names = "--jobs", paramLabel = "N", description = "Runs at once, each on one thread, 1.."
            + ParallelEvaluator.MAX_THREADS + " (default: all ${sys:available.cores} cores).")
    Integer jobs;

    /** What the command does instead of running the experiment: at most one of these. */
    static final class Instead {
        @Option(names = "--tasks", description = "Print one command per (arm, seed), to run elsewhere; run nothing.")
        boolean tasks;

        @ArgGroup(exclusive = false, multiplicity = "1")
        Report report;
    }

    /** The report, and the arms it compares; the group is there exactly when --report is given. */
    static final class Report {
        @Option(names = "--report", required = true, description = "Write the report of the finished runs; run nothing.")
        boolean report;

        @Option(names = "--compare", paramLabel = "ARM", split = ",", description = "With --report: report"
                + " only these arms, the first as the baseline the others are tested against, into DIR/compare-<arm>+<arm>..."
                + " (say, an arm against a control that is not the file's first arm).")
        List<String> compare;
    }

    @ArgGroup(exclusive = true)
    Instead instead;

    static {
        System.setProperty("available.cores", Integer.toString(Runtime.getRuntime().availableProcessors()));
    }

    @Override
    public Integer call() throws Exception {
        if (out.toString().isEmpty()) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--out: the path is empty; name a folder");
        }
        if (OutputFiles.isRunFolder(out)) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--out: " + out + " is a run folder, not an"
                    + " experiment's; choose another folder");
        }
        Experiment experiment = selected(ExperimentFile.read(file));
        if (instead != null && instead.tasks) {
            printTasks(experiment);
            return ExitCode.OK;
        }
        Report report = instead == null ? null : instead.report;
        if (report != null && report.compare != null) {
            Experiment compared = compared(experiment, report.compare);
            String folder = "compare-" + String.join("+", compared.arms().stream().map(Arm::name).toList());
            return ExperimentReportWriter.write(compared, out, out.resolve(folder), spec.commandLine().getOut());
        }
        if (report != null) {
            return ExperimentReportWriter.write(experiment, out, out, spec.commandLine().getOut());
        }
        return run(experiment);
    }

    /** The experiment as the options narrow it. */
    private Experiment selected(Experiment experiment) {
        if (seeds != null) {
            Seeds parsed = Seeds.parse(seeds);
            if (parsed == null) {
                throw new CommandLine.ParameterException(spec.commandLine(), "--seeds: expected A-B (0 <= A <= B, at "
                        + "most " + Seeds.MAX_COUNT + " seeds) or one seed, found '" + seeds + "'");
            }
            experiment = experiment.withSeeds(parsed);
        }
        if (generations != null) {
            if (!RunConfig.GENERATIONS.numbers().allows(generations)) {
                throw new CommandLine.ParameterException(spec.commandLine(), "--generations must be in "
                        + RunConfig.GENERATIONS.numbers().text() + ", was " + generations);
            }
            experiment = experiment.withGenerations(generations);
        }
        if (arm != null) {
            Arm chosen = experiment.arm(arm).orElseThrow(() -> new CommandLine.ParameterException(spec.commandLine(),
                    "--arm: " + file + " has no arm '" + arm + "'"));
            experiment = experiment.only(chosen);
        }
        return experiment;
    }

    /** The arms {@code --compare} names, in its order. */
    private Experiment compared(Experiment experiment, List<String> compare) {
        if (arm != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--compare and --arm cannot be combined");
        }
        List<Arm> chosen = new ArrayList<>();
        for (String name : compare) {
            Arm named = experiment.arm(name.strip()).orElseThrow(() -> new CommandLine.ParameterException(
                    spec.commandLine(), "--compare: " + file + " has no arm '" + name.strip() + "'"));
            if (chosen.contains(named)) {
                throw new CommandLine.ParameterException(spec.commandLine(), "--compare names '" + named.name()
                        + "' twice");
            }
            chosen.add(named);
        }
        if (chosen.size() < 2) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--compare needs at least two arms: a"
                    + " baseline and an arm to test against it");
        }
        return experiment.only(chosen);
    }

    private void printTasks(Experiment experiment) {
        if (!Files.isRegularFile(file)) {
            // A pipe (cat e | ... /dev/stdin) is gone once read; each task would find nothing there.
            throw new CommandLine.ParameterException(spec.commandLine(), file + " is not a regular file (a pipe?);"
                    + " each task reads the experiment file again, so save it to a file and name that");
        }
        PrintWriter console = spec.commandLine().getOut();
        String program = Invocation.selfContained();
        for (String path : List.of(program, file.toAbsolutePath().toString(), out.toAbsolutePath().toString())) {
            if (path.indexOf('\n') >= 0 || path.indexOf('\r') >= 0) {
                throw new CommandLine.ParameterException(spec.commandLine(), "the path '" + path.replaceAll(
                        "[\r\n]", "?") + "' holds a line break, which would split its tasks over several lines;"
                        + " rename it");
            }
        }
        String fileWord = GenerationReport.shellWord(file.toAbsolutePath().toString());
        String outWord = GenerationReport.shellWord(out.toAbsolutePath().toString());
        for (Experiment.Task task : experiment.tasks()) {
            List<String> words = new ArrayList<>(List.of(program, "experiment", fileWord, "--out", outWord,
                    "--arm", GenerationReport.shellWord(task.arm().name()), "--seeds", Long.toString(task.seed())));
            if (generations != null) {
                words.addAll(List.of("--generations", Integer.toString(generations)));
            }
            words.addAll(List.of("--jobs", "1"));
            console.println(String.join(" ", words));
        }
    }

    @SuppressWarnings("try") // the signal handler is needed for its scope only, never named in it
    private int run(Experiment experiment) throws Exception {
        int jobCount = jobs == null ? Runtime.getRuntime().availableProcessors() : jobs;
        if (jobCount < 1 || jobCount > ParallelEvaluator.MAX_THREADS) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--jobs must be in 1.."
                    + ParallelEvaluator.MAX_THREADS + ", was " + jobCount);
        }
        PrintWriter console = spec.commandLine().getOut();
        int runs = experiment.tasks().size();
        console.printf(Locale.ROOT, "Experiment %s: %d arm%s x %d seed%s (%s) = %d runs of %d generations into %s, "
                        + "%d at once%n", file, experiment.arms().size(), experiment.arms().size() == 1 ? "" : "s",
                experiment.seeds().count(), experiment.seeds().count() == 1 ? "" : "s", experiment.seeds(), runs,
                experiment.generations(), out, jobCount);
        ExperimentProgress progress = new ExperimentProgress(console, System::nanoTime);
        ExperimentRunner runner = new ExperimentRunner(experiment, out, jobCount, Version.current());
        try (StopOnSignal stop = new StopOnSignal()) {
            try {
                runner.run(progress);
            } catch (InterruptedException e) {
                console.printf(Locale.ROOT, "Stopped: %d of %d runs finished, the others keep what they finished. "
                        + "Run the same command again to continue.%n", progress.runsDone(), runs);
                console.flush();
                return ExitCode.INTERRUPTED;
            }
        }
        console.printf(Locale.ROOT, "All %d runs finished. Report: %s experiment %s --out %s --report%n", runs,
                Invocation.command(), GenerationReport.shellWord(file.toString()),
                GenerationReport.shellWord(out.toString()));
        return ExitCode.OK;
    }
}
