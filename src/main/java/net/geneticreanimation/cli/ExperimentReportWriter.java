package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import net.geneticreanimation.experiment.Experiment;
import net.geneticreanimation.experiment.ExperimentReport;
import net.geneticreanimation.experiment.ExperimentResults;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.render.BandChart;
import net.geneticreanimation.render.ChartLook;

/** {@code experiment --report}: writes report.md, summary.csv, runs.csv and the chart into the experiment's folder. */
final class ExperimentReportWriter {
    static final int CHART_WIDTH = 900;
    static final int CHART_HEIGHT = 520;

    private ExperimentReportWriter() {
    }

    static int write(Experiment experiment, Path out, PrintWriter console) throws IOException, InputFileException,
            InvalidSettingException {
        if (!Files.isDirectory(out)) {
            throw new InputFileException(out, 0, "no such experiment folder; run the experiment first");
        }
        ExperimentReport report = new ExperimentReport(experiment, ExperimentResults.read(experiment, out));
        if (report.finished() == 0) {
            throw new InputFileException(out, 0, "no run of " + experiment.file() + " has finished yet");
        }
        ChartLook.writePng(out.resolve(ExperimentReport.BEST_FITNESS_CHART),
                ChartLook.draw(BandChart.chart(null, report.bands()), CHART_WIDTH, CHART_HEIGHT));
        AtomicFiles.write(out.resolve(ExperimentReport.SUMMARY), report.summaryCsv());
        AtomicFiles.write(out.resolve(ExperimentReport.RUNS), report.runsCsv());
        AtomicFiles.write(out.resolve(ExperimentReport.MARKDOWN), report.markdown());
        console.printf(Locale.ROOT, "%d of %d runs finished; wrote %s, %s, %s and %s%n", report.finished(),
                report.expected(), out.resolve(ExperimentReport.MARKDOWN), ExperimentReport.SUMMARY,
                ExperimentReport.RUNS, ExperimentReport.BEST_FITNESS_CHART);
        return Main.OK;
    }
}
