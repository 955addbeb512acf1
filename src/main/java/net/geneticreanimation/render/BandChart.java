package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.util.List;
import net.geneticreanimation.experiment.ExperimentReport;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.DeviationRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * An experiment's arms on one chart: per generation, the median of the runs' best fitness as a
 * line and the band from its 25th to its 75th percentile, shaded, each arm in its own colour
 * ({@link Palette#series}, in arm order). Stateless.
 */
public final class BandChart {
    private BandChart() {
    }

    public static JFreeChart chart(String title, List<ExperimentReport.Band> bands) {
        return chart(title, bands, "px");
    }

    /** As {@link #chart(String, List)}, the fitness axis in {@code unit} (null: each arm's own, named with it). */
    public static JFreeChart chart(String title, List<ExperimentReport.Band> bands, String unit) {
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        DeviationRenderer renderer = new DeviationRenderer(true, false);
        renderer.setAlpha(0.18f);
        int generations = 1;
        for (int i = 0; i < bands.size(); i++) {
            ExperimentReport.Band band = bands.get(i);
            YIntervalSeries series = new YIntervalSeries(band.name(), false, false);
            double[] median = band.median();
            double[] low = band.low();
            double[] high = band.high();
            for (int g = 0; g < median.length; g++) {
                series.add(g, median[g], low[g], high[g]);
            }
            generations = Math.max(generations, median.length);
            data.addSeries(series);
            Color colour = Palette.series(i);
            renderer.setSeriesPaint(i, colour);
            renderer.setSeriesFillPaint(i, colour);
            renderer.setSeriesStroke(i, new BasicStroke(2f));
        }
        NumberAxis generationAxis = new NumberAxis("generation");
        generationAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        generationAxis.setRange(-0.5, Math.max(generations - 1, 1) + 0.5);
        NumberAxis fitnessAxis = new NumberAxis("best fitness (" + (unit == null ? "each arm's unit"
                : unit) + "): median and 25th-75th percentile");
        fitnessAxis.setAutoRangeIncludesZero(false);
        return ChartLook.chart(title, new XYPlot(data, generationAxis, fitnessAxis, renderer));
    }
}
