package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Stroke;
import java.util.List;
import net.geneticreanimation.io.StatsFile;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * Several runs' fitness on one chart: each run in its own colour, its maximum as a solid line,
 * its mean dashed and its minimum dotted. Failed counts are left out (one chart of bars per run
 * would hide the lines; {@link FitnessPlot} shows them). Generations in which every animal failed
 * are gaps. Not thread-safe.
 */
public final class FitnessOverlay {
    private static final Stroke MAX_STROKE = new BasicStroke(2f);
    private static final Stroke MEAN_STROKE = new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND,
            1f, new float[] {6f, 4f}, 0f);
    private static final Stroke MIN_STROKE = new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND,
            1f, new float[] {2f, 3f}, 0f);

    /** One run: its name in the legend and its {@code stats.csv}. */
    public record Run(String name, List<StatsFile.Row> rows) {
        public Run {
            rows = List.copyOf(rows);
        }
    }

    private FitnessOverlay() {
    }

    /** The chart of {@code runs}, titled {@code title} (null: none). Run i is drawn in {@link Palette#series}(i). */
    public static JFreeChart chart(String title, List<Run> runs) {
        XYSeriesCollection data = new XYSeriesCollection();
        XYLineAndShapeRenderer lines = new XYLineAndShapeRenderer(true, false);
        int last = 0;
        for (int i = 0; i < runs.size(); i++) {
            Run run = runs.get(i);
            XYSeries max = new XYSeries(run.name() + " max", true, false);
            XYSeries mean = new XYSeries(run.name() + " mean", true, false);
            XYSeries min = new XYSeries(run.name() + " min", true, false);
            for (StatsFile.Row row : run.rows()) {
                boolean any = row.anyCompleted();
                max.add(row.generation(), any ? (Double) row.max() : null, false);
                mean.add(row.generation(), any ? (Double) row.mean() : null, false);
                min.add(row.generation(), any ? (Double) row.min() : null, false);
                last = Math.max(last, row.generation());
            }
            Color colour = Palette.series(i);
            XYSeries[] series = {max, mean, min};
            Stroke[] strokes = {MAX_STROKE, MEAN_STROKE, MIN_STROKE};
            for (int s = 0; s < series.length; s++) {
                int index = data.getSeriesCount();
                data.addSeries(series[s]);
                lines.setSeriesPaint(index, colour);
                lines.setSeriesStroke(index, strokes[s]);
            }
        }
        NumberAxis generationAxis = new NumberAxis("generation");
        generationAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        generationAxis.setRange(-0.5, Math.max(last, 1) + 0.5);
        NumberAxis fitnessAxis = new NumberAxis("fitness (px)");
        fitnessAxis.setAutoRangeIncludesZero(false);
        return ChartLook.chart(title, new XYPlot(data, generationAxis, fitnessAxis, lines));
    }
}
