package net.geneticreanimation.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.text.DecimalFormat;
import java.text.DecimalFormatSymbols;
import java.util.Locale;
import java.util.function.IntConsumer;
import javax.swing.Timer;
import net.geneticreanimation.evolution.FitnessStats;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.AtomicFiles;
import org.jfree.chart.ChartMouseEvent;
import org.jfree.chart.ChartMouseListener;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.labels.StandardXYToolTipGenerator;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.ui.Layer;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.StandardXYBarPainter;
import org.jfree.chart.renderer.xy.XYBarRenderer;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.title.LegendTitle;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The fitness chart: maximum, mean and minimum fitness per generation (over the creatures
 * whose simulation completed), and the number of failed creatures as bars on a second axis.
 * A generation in which every creature failed has no fitness points. Clicking the chart picks
 * the nearest generation. The chart itself needs no display; {@link #component()} makes the
 * Swing panel that shows it.
 *
 * <p>Confined to the Event Dispatch Thread once shown: JFreeChart fires change events
 * synchronously, so series are changed there only. Every change redraws the whole chart, which
 * costs the evolution threads real time when generations arrive several times a second, so
 * changes are gathered and shown at most every {@link #REDRAW_DELAY_MS} ms ({@link #flush}
 * shows them at once).
 */
public final class FitnessChart {
    public static final Color MAX_COLOUR = new Color(120, 219, 80);
    public static final Color MEAN_COLOUR = new Color(235, 190, 80);
    public static final Color MIN_COLOUR = new Color(225, 95, 95);
    public static final Color FAILED_COLOUR = new Color(150, 150, 175);
    static final Color PLOT_BACKGROUND = new Color(27, 30, 40);
    static final Color GRID = new Color(70, 74, 88);
    static final Color LABEL = new Color(200, 202, 212);

    private final XYSeries max = new XYSeries("max", true, false);
    private final XYSeries mean = new XYSeries("mean", true, false);
    private final XYSeries min = new XYSeries("min", true, false);
    private final XYSeries failed = new XYSeries("failed", true, false);
    /** How long new points may wait before the chart is redrawn. */
    static final int REDRAW_DELAY_MS = 250;

    private final JFreeChart chart;
    private final Timer redraw = new Timer(REDRAW_DELAY_MS, e -> flush());
    /** Whether a Swing panel shows the chart: only then are redraws gathered. */
    private boolean shown;
    /** Whether the pointer is over the chart: then new points wait, so nothing moves under it. */
    private boolean held;
    private final XYPlot plot;
    private final NumberAxis failedAxis = new NumberAxis("failed");
    private final NumberAxis generationAxis = new NumberAxis("generation");
    private ValueMarker selected;

    public FitnessChart() {
        redraw.setRepeats(false);
        XYSeriesCollection fitness = new XYSeriesCollection();
        fitness.addSeries(max);
        fitness.addSeries(mean);
        fitness.addSeries(min);
        generationAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        generationAxis.setRange(-0.5, 1.5);
        NumberAxis fitnessAxis = new NumberAxis("fitness (px)");
        fitnessAxis.setAutoRangeIncludesZero(false);
        XYLineAndShapeRenderer lines = new XYLineAndShapeRenderer(true, true);
        Color[] colours = {MAX_COLOUR, MEAN_COLOUR, MIN_COLOUR};
        Shape[] markers = {new Rectangle2D.Double(-4, -4, 8, 8), new Ellipse2D.Double(-4.5, -4.5, 9, 9),
                new Polygon(new int[] {0, 5, 0, -5}, new int[] {-5, 0, 5, 0}, 4)};
        for (int i = 0; i < colours.length; i++) {
            lines.setSeriesPaint(i, colours[i]);
            lines.setSeriesStroke(i, new BasicStroke(2f));
            lines.setSeriesShape(i, markers[i]);
        }
        lines.setDefaultToolTipGenerator(new StandardXYToolTipGenerator("{0} fitness of generation {1}: {2}",
                new DecimalFormat("0", DecimalFormatSymbols.getInstance(Locale.ROOT)),
                new DecimalFormat("0.00", DecimalFormatSymbols.getInstance(Locale.ROOT))));
        plot = new XYPlot(fitness, generationAxis, fitnessAxis, lines);
        failedAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        failedAxis.setRange(0, 3);
        plot.setRangeAxis(1, failedAxis);
        plot.setDataset(1, new XYSeriesCollection(failed));
        plot.mapDatasetToRangeAxis(1, 1);
        XYBarRenderer bars = new XYBarRenderer(0.6);
        bars.setBarPainter(new StandardXYBarPainter());
        bars.setShadowVisible(false);
        bars.setSeriesPaint(0, new Color(FAILED_COLOUR.getRed(), FAILED_COLOUR.getGreen(), FAILED_COLOUR.getBlue(), 140));
        plot.setRenderer(1, bars);
        chart = new JFreeChart(null, new Font(Font.SANS_SERIF, Font.BOLD, 13), plot, true);
        style();
    }

    private void style() {
        chart.setBackgroundPaint(WorldPainter.BACKGROUND);
        plot.setBackgroundPaint(PLOT_BACKGROUND);
        plot.setDomainGridlinePaint(GRID);
        plot.setRangeGridlinePaint(GRID);
        plot.setOutlinePaint(GRID);
        for (int i = 0; i < plot.getRangeAxisCount(); i++) {
            styleAxis(plot.getRangeAxis(i));
        }
        styleAxis(plot.getDomainAxis());
        LegendTitle legend = chart.getLegend();
        legend.setBackgroundPaint(WorldPainter.BACKGROUND);
        legend.setItemPaint(LABEL);
    }

    private static void styleAxis(ValueAxis axis) {
        axis.setLabelPaint(LABEL);
        axis.setTickLabelPaint(LABEL);
        axis.setAxisLinePaint(GRID);
        axis.setTickMarkPaint(GRID);
    }

    /** Adds (or replaces) one generation's points. */
    public void add(Generation generation) {
        if (shown) {
            chart.setNotify(false);
            if (!redraw.isRunning()) {
                redraw.start();
            }
        }
        FitnessStats stats = generation.stats();
        Integer x = generation.number();
        // Whole generations only, from the first: auto-ranging would pad to generation -1. Set it
        // before the points, since the fitness axis fits itself to the points in this range.
        double first = failed.getItemCount() == 0 ? x : Math.min(failed.getMinX(), x);
        double last = failed.getItemCount() == 0 ? x : Math.max(failed.getMaxX(), x);
        generationAxis.setRange(first - 0.5, Math.max(last, first + 1) + 0.5);
        boolean anyCompleted = stats.failed() < stats.size();
        // No point (a gap in the line) when every creature failed: FAILED_FITNESS is not a fitness.
        max.addOrUpdate(x, anyCompleted ? (Double) stats.max() : null);
        mean.addOrUpdate(x, anyCompleted ? (Double) stats.mean() : null);
        min.addOrUpdate(x, anyCompleted ? (Double) stats.min() : null);
        failed.addOrUpdate(x, (Integer) stats.failed());
    }

    /**
     * Removes every point, for a new run of {@code populationSize} worms per generation. The
     * failed-count axis then spans three populations, so its bars stay in the bottom third.
     */
    public void clear(int populationSize) {
        failedAxis.setRange(0, 3.0 * populationSize);
        failedAxis.setTickUnit(new NumberTickUnit(Math.max(1, populationSize / 2)));
        generationAxis.setRange(-0.5, 1.5);
        max.clear();
        mean.clear();
        min.clear();
        failed.clear();
        select(-1);
        flush();
    }

    /** Shows every point added so far now, in one redraw (unless {@link #hold held}). */
    public void flush() {
        redraw.stop();
        if (!held) {
            chart.setNotify(true);
        }
    }

    /** While held, points added wait unseen, so the chart's range stays still; letting go shows them. */
    void hold(boolean hold) {
        held = hold;
        if (!hold) {
            flush();
        }
    }

    /** Marks generation {@code number} as the one replayed; -1 marks none. */
    public void select(int number) {
        if (selected != null) {
            plot.removeDomainMarker(0, selected, Layer.BACKGROUND);
            selected = null;
        }
        if (number >= 0) {
            selected = new ValueMarker(number, new Color(220, 222, 230, 150), new BasicStroke(1f));
            plot.addDomainMarker(selected, Layer.BACKGROUND);
        }
    }

    public int generations() {
        return failed.getItemCount();
    }

    JFreeChart chart() {
        return chart;
    }

    /** The chart drawn into a new image. */
    public BufferedImage render(int width, int height) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        chart.draw(g, new Rectangle2D.Double(0, 0, width, height));
        g.dispose();
        return image;
    }

    /** Writes the chart as a PNG, atomically. */
    public void writePng(Path file, int width, int height) throws IOException {
        ByteArrayOutputStream png = new ByteArrayOutputStream();
        // The picture shows the run, not which generation the window replays.
        ValueMarker marker = selected;
        if (marker != null) {
            plot.removeDomainMarker(0, marker, Layer.BACKGROUND, false);
        }
        try {
            ChartUtils.writeChartAsPNG(png, chart, width, height);
        } finally {
            if (marker != null) {
                plot.addDomainMarker(0, marker, Layer.BACKGROUND, false);
            }
        }
        AtomicFiles.write(file, png.toByteArray());
    }

    /** A Swing panel showing the chart; clicking tells {@code onGeneration} the generation nearest the click. */
    ChartPanel component(IntConsumer onGeneration) {
        ChartPanel panel = new ChartPanel(chart, false, false, false, false, true);
        shown = true;
        panel.setMouseZoomable(false);
        panel.setPopupMenu(null);
        panel.addChartMouseListener(new ChartMouseListener() {
            @Override
            public void chartMouseClicked(ChartMouseEvent event) {
                Rectangle2D area = panel.getScreenDataArea();
                double x = plot.getDomainAxis().java2DToValue(event.getTrigger().getX(), area,
                        plot.getDomainAxisEdge());
                int number = (int) Math.round(x);
                if (number >= 0 && failed.indexOf(number) >= 0) {
                    onGeneration.accept(number);
                }
            }

            @Override
            public void chartMouseMoved(ChartMouseEvent event) {
            }
        });
        return panel;
    }
}
