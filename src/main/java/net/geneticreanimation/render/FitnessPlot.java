package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Polygon;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import net.geneticreanimation.io.StatsFile;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.StandardXYBarPainter;
import org.jfree.chart.renderer.xy.XYBarRenderer;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * One run's fitness chart: maximum, mean and minimum fitness per generation (over the animals
 * whose simulation completed) as lines with markers, and the number of failed animals as bars on
 * a second axis. A generation in which every animal failed has a bar but no fitness points. The
 * window shows it live; {@code plot} draws it from a run's {@code stats.csv}; both through this
 * class, so they look the same.
 *
 * <p>Not thread-safe: JFreeChart fires change events synchronously, so change it from the
 * thread that draws it (in the window, the Event Dispatch Thread).
 */
public final class FitnessPlot {
    private final XYSeries max = new XYSeries("max", true, false);
    private final XYSeries mean = new XYSeries("mean", true, false);
    private final XYSeries min = new XYSeries("min", true, false);
    private final XYSeries failed = new XYSeries("failed", true, false);
    /** The middle 80 and 50 per cent of each generation's fitness, where the animals are known. */
    private final org.jfree.data.xy.YIntervalSeries outer = new org.jfree.data.xy.YIntervalSeries("10-90 %", true, false);
    private final org.jfree.data.xy.YIntervalSeries inner = new org.jfree.data.xy.YIntervalSeries("25-75 %, median",
            true, false);
    private final NumberAxis generationAxis = new NumberAxis("generation");
    private final NumberAxis failedAxis = new NumberAxis("failed");
    private final XYPlot plot;
    private final JFreeChart chart;
    private final XYLineAndShapeRenderer lines = new XYLineAndShapeRenderer(true, true);
    /** Beyond this many generations the points' markers would merge into bands: lines only. */
    static final int MARKERS_UP_TO = 100;
    private int mostFailed;

    /** An empty chart for runs of {@code populationSize} animals per generation, titled {@code title} (null: none). */
    public FitnessPlot(String title, int populationSize) {
        XYSeriesCollection fitness = new XYSeriesCollection();
        fitness.addSeries(max);
        fitness.addSeries(mean);
        fitness.addSeries(min);
        generationAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        NumberAxis fitnessAxis = new NumberAxis("fitness (px)");
        fitnessAxis.setAutoRangeIncludesZero(false);
        Color[] colours = {Palette.MAX, Palette.MEAN, Palette.MIN};
        Shape[] markers = {new Rectangle2D.Double(-4, -4, 8, 8), new Ellipse2D.Double(-4.5, -4.5, 9, 9),
                new Polygon(new int[] {0, 5, 0, -5}, new int[] {-5, 0, 5, 0}, 4)};
        for (int i = 0; i < colours.length; i++) {
            lines.setSeriesPaint(i, colours[i]);
            lines.setSeriesStroke(i, new BasicStroke(2f));
            lines.setSeriesShape(i, markers[i]);
        }
        // Each series one path, and no entity (with its tooltip text) per point: both cost each
        // redraw in proportion to the generations, which a long run in the window made a large
        // share of its drawing. The window names the generation under the pointer itself (describe).
        lines.setDrawSeriesLineAsPath(true);
        lines.setDefaultCreateEntities(false);
        plot = new XYPlot(fitness, generationAxis, fitnessAxis, lines);
        failedAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        plot.setRangeAxis(1, failedAxis);
        plot.setDataset(1, new XYSeriesCollection(failed));
        plot.mapDatasetToRangeAxis(1, 1);
        XYBarRenderer bars = new XYBarRenderer(0.6);
        bars.setBarPainter(new StandardXYBarPainter());
        bars.setShadowVisible(false);
        bars.setDefaultCreateEntities(false);
        bars.setSeriesPaint(0, new Color(Palette.FAILED.getRed(), Palette.FAILED.getGreen(), Palette.FAILED.getBlue(), 140));
        plot.setRenderer(1, bars);
        org.jfree.data.xy.YIntervalSeriesCollection bands = new org.jfree.data.xy.YIntervalSeriesCollection();
        bands.addSeries(outer);
        bands.addSeries(inner);
        plot.setDataset(2, bands);
        plot.mapDatasetToRangeAxis(2, 0);
        // Behind the lines (the plot draws its last dataset first); the median a thin dashed line.
        org.jfree.chart.renderer.xy.DeviationRenderer spread = new org.jfree.chart.renderer.xy.DeviationRenderer(true,
                false);
        spread.setAlpha(0.22f);
        spread.setDefaultCreateEntities(false);
        spread.setDrawSeriesLineAsPath(true);
        for (int i = 0; i < 2; i++) {
            spread.setSeriesPaint(i, Palette.BAND);
            spread.setSeriesFillPaint(i, Palette.BAND);
        }
        spread.setSeriesLinesVisible(0, false);
        spread.setSeriesStroke(1, new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 1f,
                new float[] {4f, 3f}, 0f));
        plot.setRenderer(2, spread);
        chart = ChartLook.chart(title, plot);
        clear(populationSize);
    }

    /** The chart of a whole {@code stats.csv}. */
    /** The fitness axis named with {@code unit}, the run's task's (px by default); returns this plot. */
    public FitnessPlot inUnit(String unit) {
        plot.getRangeAxis().setLabel("fitness (" + unit + ")");
        return this;
    }

    public static FitnessPlot of(String title, int populationSize, List<StatsFile.Row> rows) {
        FitnessPlot plot = new FitnessPlot(title, populationSize);
        rows.forEach(plot::add);
        return plot;
    }

    /** Adds (or replaces) one generation's points. */
    public void add(StatsFile.Row row) {
        Integer x = row.generation();
        // Whole generations only, from the first: auto-ranging would pad to generation -1. Set it
        // before the points, since the fitness axis fits itself to the points in this range.
        double first = failed.getItemCount() == 0 ? x : Math.min(failed.getMinX(), x);
        double last = failed.getItemCount() == 0 ? x : Math.max(failed.getMaxX(), x);
        generationAxis.setRange(first - 0.5, Math.max(last, first + 1) + 0.5);
        boolean anyCompleted = row.anyCompleted();
        // No point (a gap in the line) when every animal failed: FAILED_FITNESS is not a fitness.
        max.addOrUpdate(x, anyCompleted ? (Double) row.max() : null);
        mean.addOrUpdate(x, anyCompleted ? (Double) row.mean() : null);
        min.addOrUpdate(x, anyCompleted ? (Double) row.min() : null);
        failed.addOrUpdate(x, (Integer) row.failed());
        lines.setDefaultShapesVisible(failed.getItemCount() <= MARKERS_UP_TO);
        if (row.failed() > mostFailed) {
            mostFailed = row.failed();
            showFailedAxis();
        }
    }

    /** Adds (or replaces) how generation {@code number}'s fitness is spread. */
    public void addBands(int number, FitnessBands bands) {
        for (org.jfree.data.xy.YIntervalSeries series : List.of(outer, inner)) {
            withoutGeneration(series, number);
        }
        outer.add(number, bands.p50(), bands.p10(), bands.p90());
        inner.add(number, bands.p50(), bands.p25(), bands.p75());
    }

    /** Removes generation {@code number}'s item from {@code series}, if it has one (rare: a generation added again). */
    private static void withoutGeneration(org.jfree.data.xy.YIntervalSeries series, int number) {
        int known = series.indexOf((double) number);
        if (known < 0) {
            return;
        }
        List<double[]> kept = new java.util.ArrayList<>();
        for (int i = 0; i < series.getItemCount(); i++) {
            if (i != known) {
                kept.add(new double[] {series.getX(i).doubleValue(), series.getYValue(i), series.getYLowValue(i),
                        series.getYHighValue(i)});
            }
        }
        series.clear();
        kept.forEach(item -> series.add(item[0], item[1], item[2], item[3]));
    }

    /** The bands shown: the 10-90 % band (series 0) and the 25-75 % one (series 1), median as y. */
    public org.jfree.data.xy.YIntervalSeriesCollection bands() {
        return (org.jfree.data.xy.YIntervalSeriesCollection) plot.getDataset(2);
    }

    /**
     * The failed-count axis spans three times the most failures so far, so its bars stay in the
     * bottom third; with none, it is not shown at all (a 0 to 30 axis over nothing says nothing).
     */
    private void showFailedAxis() {
        failedAxis.setVisible(mostFailed > 0);
        failedAxis.setRange(0, 3.0 * Math.max(1, mostFailed));
        failedAxis.setTickUnit(new NumberTickUnit(Math.max(1, mostFailed / 2)));
    }

    /** Removes every point, for a new run of {@code populationSize} animals per generation. */
    public void clear(int populationSize) {
        mostFailed = 0;
        showFailedAxis();
        lines.setDefaultShapesVisible(true);
        generationAxis.setRange(-0.5, 1.5);
        max.clear();
        mean.clear();
        min.clear();
        failed.clear();
        outer.clear();
        inner.clear();
    }

    /** How many generations the chart shows. */
    public int generations() {
        return failed.getItemCount();
    }

    /** Whether generation {@code number} is on the chart. */
    public boolean shows(int number) {
        return failed.indexOf(number) >= 0;
    }

    /**
     * What the chart shows of generation {@code number}, for a tooltip: "generation 7: max
     * 192.88, mean 120.31, min 40.12 px", with the failed animals if any; empty if it is not on
     * the chart.
     */
    public Optional<String> describe(int number) {
        int index = failed.indexOf(number);
        if (index < 0) {
            return Optional.empty();
        }
        Number top = max.getY(index);
        if (top == null) {
            return Optional.of("generation " + number + ": every animal failed");
        }
        String text = String.format(Locale.ROOT, "generation %d: max %.2f, mean %.2f, min %.2f px", number,
                top.doubleValue(), mean.getY(index).doubleValue(), min.getY(index).doubleValue());
        int failures = failed.getY(index).intValue();
        return Optional.of(failures == 0 ? text : text + ", " + failures + " failed");
    }

    public JFreeChart chart() {
        return chart;
    }

    public XYPlot plot() {
        return plot;
    }

    /** The chart drawn into a new image. */
    public BufferedImage render(int width, int height) {
        return ChartLook.draw(chart, width, height);
    }
}
