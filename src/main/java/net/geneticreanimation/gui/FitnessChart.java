package net.geneticreanimation.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.event.MouseEvent;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.IntConsumer;
import javax.swing.Timer;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.render.ChartLook;
import net.geneticreanimation.render.ChartTheme;
import net.geneticreanimation.render.FitnessBands;
import net.geneticreanimation.render.FitnessPlot;
import org.jfree.chart.ChartMouseEvent;
import org.jfree.chart.ChartMouseListener;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.ui.Layer;

/**
 * The window's fitness chart: a {@link FitnessPlot} (the same picture {@code plot} draws) that
 * grows as generations arrive, marks the generation replayed, and picks the generation nearest
 * a click. The chart itself needs no display; {@link #component} makes the Swing panel that
 * shows it.
 *
 * <p>Confined to the Event Dispatch Thread once shown: JFreeChart fires change events
 * synchronously, so series are changed there only. Every change redraws the whole chart, which
 * costs the evolution threads real time when generations arrive several times a second, so
 * changes are gathered and shown at most every {@link #REDRAW_DELAY_MS} ms ({@link #flush}
 * shows them at once).
 */
public final class FitnessChart {
    /**
     * How long new points may wait before the chart is redrawn: each redraw takes from
     * evolution, so while generations arrive several times a second it is redrawn rarely
     * (measured in docs/history/performance.md).
     */
    static final int REDRAW_DELAY_MS = 2000;

    private final FitnessPlot fitness = new FitnessPlot(null, 1);
    private final JFreeChart chart = fitness.chart();
    private final XYPlot plot = fitness.plot();
    private final Timer redraw = new Timer(REDRAW_DELAY_MS, e -> flush());
    /** Whether a Swing panel shows the chart: only then are redraws gathered. */
    private boolean shown;
    /** Whether the pointer is over the chart: then new points wait, so nothing moves under it. */
    private boolean held;
    private ValueMarker selected;

    /** What the chart says before its first generation. */
    static final String EMPTY = "No generations yet: Start (F5) evolves a run; File > Open run (Ctrl+R) shows one";

    public FitnessChart() {
        redraw.setRepeats(false);
        plot.setNoDataMessage(EMPTY);
        plot.setNoDataMessagePaint(net.geneticreanimation.render.Palette.LABEL);
    }

    /** Adds (or replaces) one generation's points. */
    public void add(Generation generation) {
        if (shown) {
            chart.setNotify(false);
            if (!redraw.isRunning()) {
                redraw.start();
            }
        }
        fitness.add(StatsFile.Row.of(generation));
        FitnessBands.of(generation.individuals()).ifPresent(bands -> fitness.addBands(generation.number(), bands));
    }

    /** Names the fitness axis with {@code unit}, the run's task's. */
    public void unit(String unit) {
        fitness.inUnit(unit);
    }

    /** Removes every point, for a new run of {@code populationSize} animals per generation. */
    public void clear(int populationSize) {
        fitness.clear(populationSize);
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

    /** The chart's plot, drawn by the render package. */
    FitnessPlot plot() {
        return fitness;
    }

    public int generations() {
        return fitness.generations();
    }

    JFreeChart chart() {
        return chart;
    }

    /** The chart drawn into a new image. */
    public BufferedImage render(int width, int height) {
        return fitness.render(width, height);
    }

    /** Writes the chart, titled {@code title} (null: none) in {@code theme}, as a PNG, atomically. */
    public void writePng(Path file, int width, int height, String title, ChartTheme theme) throws IOException {
        ChartLook.writePng(file, picture(width, height, title, theme));
    }

    /**
     * The chart as exported: it shows the run, not which generation the window replays, so the
     * replayed generation's marker is left out. It is put back only once the picture is drawn,
     * since a copy of the chart shares its plot's lists of markers.
     */
    BufferedImage picture(int width, int height, String title, ChartTheme theme) {
        ValueMarker marker = selected;
        if (marker != null) {
            plot.removeDomainMarker(0, marker, Layer.BACKGROUND, false);
        }
        try {
            return ChartLook.stack(List.of(ChartLook.restyled(chart, title, theme)), width, height, theme);
        } finally {
            if (marker != null) {
                plot.addDomainMarker(0, marker, Layer.BACKGROUND, false);
            }
        }
    }

    /** The generation whose points lie nearest {@code x} on {@code panel}, which shows this chart (-1 left of them). */
    private int nearestGeneration(ChartPanel panel, int x) {
        Rectangle2D area = panel.getScreenDataArea();
        double generation = plot.getDomainAxis().java2DToValue(x, area, plot.getDomainAxisEdge());
        return generation < -0.5 ? -1 : (int) Math.round(generation);
    }

    /** A Swing panel showing the chart; clicking tells {@code onGeneration} the generation nearest the click. */
    ChartPanel component(IntConsumer onGeneration) {
        ChartPanel panel = new ChartPanel(chart, false, false, false, false, true) {
            @Override
            public String getToolTipText(MouseEvent event) {
                return fitness.describe(nearestGeneration(this, event.getX())).orElse(null);
            }
        };
        shown = true;
        panel.setMouseZoomable(false);
        panel.setPopupMenu(null);
        panel.addChartMouseListener(new ChartMouseListener() {
            @Override
            public void chartMouseClicked(ChartMouseEvent event) {
                int number = nearestGeneration(panel, event.getTrigger().getX());
                if (fitness.shows(number)) {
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
