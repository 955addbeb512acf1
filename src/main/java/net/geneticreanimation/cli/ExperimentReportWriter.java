package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.experiment.ArmResult;
import net.geneticreanimation.experiment.Experiment;
import net.geneticreanimation.experiment.ExperimentReport;
import net.geneticreanimation.experiment.ExperimentResults;
import net.geneticreanimation.experiment.RunResult;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.ReadFiles;
import net.geneticreanimation.render.BandChart;
import net.geneticreanimation.render.BodySheet;
import net.geneticreanimation.render.ChartLook;

/** {@code experiment --report}: writes report.md, summary.csv, runs.csv and the chart, into the experiment's folder or a comparison's. */
final class ExperimentReportWriter {
    static final int CHART_WIDTH = 900;
    static final int CHART_HEIGHT = 520;

    private ExperimentReportWriter() {
    }

    /** Reads the runs of {@code experiment} in {@code out} and writes the report into {@code into}. */
    static int write(Experiment experiment, Path out, Path into, PrintWriter console) throws IOException,
            InputFileException, InvalidSettingException {
        if (!Files.isDirectory(out)) {
            throw new InputFileException(out, 0, "no such experiment folder; run the experiment first");
        }
        ExperimentReport report = new ExperimentReport(experiment, ExperimentResults.read(experiment, out));
        if (report.finished() == 0) {
            throw new InputFileException(out, 0, "no run of " + experiment.file() + " has finished yet");
        }
        Files.createDirectories(into);
        for (String name : List.of(ExperimentReport.BEST_FITNESS_CHART, ExperimentReport.SUMMARY, ExperimentReport.RUNS,
                ExperimentReport.MARKDOWN)) {
            OutputFiles.check("--report", into.resolve(name), reads(experiment));
        }
        for (ArmResult arm : sheetArms(experiment, report)) {
            // Every file checked before the first is written, so a refused report writes nothing.
            OutputFiles.check("--report", into.resolve(bodySheetName(arm.arm().name())), reads(experiment));
        }
        ChartLook.writePng(into.resolve(ExperimentReport.BEST_FITNESS_CHART),
                ChartLook.draw(BandChart.chart(null, report.bands(), report.unit()), CHART_WIDTH, CHART_HEIGHT));
        List<String> sheets = writeBodySheets(experiment, report, into);
        AtomicFiles.write(into.resolve(ExperimentReport.SUMMARY), report.summaryCsv());
        AtomicFiles.write(into.resolve(ExperimentReport.RUNS), report.runsCsv());
        AtomicFiles.write(into.resolve(ExperimentReport.MARKDOWN), report.markdown());
        console.printf(Locale.ROOT, "%d of %d runs finished; wrote %s, %s, %s and %s%s%n", report.finished(),
                report.expected(), into.resolve(ExperimentReport.MARKDOWN), ExperimentReport.SUMMARY,
                ExperimentReport.RUNS, ExperimentReport.BEST_FITNESS_CHART,
                sheets.isEmpty() ? "" : ", and the final bests' bodies: " + String.join(", ", sheets));
        return ExitCode.OK;
    }

    /** What a report reads besides the runs: the experiment file and the body files it names. */
    private static ReadFiles reads(Experiment experiment) {
        ReadFiles reads = ReadFiles.of(experiment.file()).values(experiment.base());
        experiment.arms().forEach(arm -> reads.values(arm.overrides()));
        return reads;
    }

    /** The arms with finished runs that evolve bodies: those that get a sheet of their bodies. */
    private static List<ArmResult> sheetArms(Experiment experiment, ExperimentReport report) {
        return report.arms().stream().filter(arm -> !arm.runs().isEmpty()
                && experiment.config(arm.runs().get(0).task()).blueprint().evolvesBody()).toList();
    }

    /** The file of an arm's final bests' bodies: for arms that evolve bodies. */
    static String bodySheetName(String arm) {
        return "bodies-" + arm + ".png";
    }

    /**
     * For every arm whose runs evolve bodies, a picture of its finished runs' final bests'
     * bodies, by seed, over the starting body; the names of the files written.
     */
    private static List<String> writeBodySheets(Experiment experiment, ExperimentReport report, Path into)
            throws IOException {
        List<String> written = new java.util.ArrayList<>();
        for (ArmResult arm : sheetArms(experiment, report)) {
            RunConfig config = experiment.config(arm.runs().get(0).task());
            String name = bodySheetName(arm.arm().name());
            OutputFiles.check("--report", into.resolve(name), reads(experiment));
            List<BodyDefinition> bodies = arm.runs().stream().map(RunResult::body).toList();
            List<String> labels = arm.runs().stream().map(run -> String.format(Locale.ROOT, "seed %d: %.0f px",
                    run.task().seed(), run.finalBest())).toList();
            ChartLook.writePng(into.resolve(name), BodySheet.draw(config.blueprint().body(), bodies, labels));
            written.add(name);
        }
        return written;
    }
}
