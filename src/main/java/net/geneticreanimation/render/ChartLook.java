package net.geneticreanimation.render;

import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import net.geneticreanimation.io.AtomicFiles;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.title.LegendTitle;
import org.jfree.chart.title.TextTitle;

/**
 * The look every chart of the program shares (dark background, grey grid, light labels), and
 * drawing charts into images with no display. Stateless; a chart must be drawn from one thread
 * at a time.
 */
public final class ChartLook {
    public static final Font TITLE_FONT = new Font(Font.SANS_SERIF, Font.BOLD, 13);

    private ChartLook() {
    }

    /** A chart of {@code plot} in the shared look, with a legend, titled {@code title} (null: none). */
    public static JFreeChart chart(String title, XYPlot plot) {
        JFreeChart chart = new JFreeChart(title, TITLE_FONT, plot, true);
        style(chart, ChartTheme.DARK, ChartTheme.DARK);
        return chart;
    }

    /**
     * {@code chart} (drawn in the dark theme) as a new chart titled {@code title} (null: none) in
     * {@code theme}; the chart itself is left as it is, so a window may export what it shows.
     */
    /** The lines a chart's title may take; the rest is cut. */
    public static final int MAX_TITLE_LINES = 2;

    public static JFreeChart restyled(JFreeChart chart, String title, ChartTheme theme) {
        JFreeChart copy;
        try {
            copy = (JFreeChart) chart.clone();
        } catch (CloneNotSupportedException e) {
            throw new IllegalStateException("a JFreeChart is cloneable", e);
        }
        if (title != null) {
            // Wrapped to at most two lines, so that a long title never covers the chart.
            TextTitle text = new TextTitle(title, TITLE_FONT);
            text.setMaximumLinesToDisplay(MAX_TITLE_LINES);
            copy.setTitle(text);
        } else {
            copy.setTitle((TextTitle) null);
        }
        if (copy.getLegend() != null) {
            // A cloned legend still lists the original's series: this one lists the copy's.
            LegendTitle legend = new LegendTitle(copy.getXYPlot());
            legend.setPosition(copy.getLegend().getPosition());
            copy.removeLegend();
            copy.addLegend(legend);
        }
        style(copy, ChartTheme.DARK, theme);
        return copy;
    }

    /** Gives {@code chart}, whose series are coloured for {@code from}, the colours of {@code to}. */
    private static void style(JFreeChart chart, ChartTheme from, ChartTheme to) {
        chart.setBackgroundPaint(to.background());
        TextTitle text = chart.getTitle();
        if (text != null) {
            text.setPaint(to.label());
        }
        XYPlot plot = chart.getXYPlot();
        plot.setBackgroundPaint(to.plotBackground());
        plot.setDomainGridlinePaint(to.grid());
        plot.setRangeGridlinePaint(to.grid());
        plot.setOutlinePaint(to.grid());
        for (int i = 0; i < plot.getRangeAxisCount(); i++) {
            style(plot.getRangeAxis(i), to);
        }
        style(plot.getDomainAxis(), to);
        LegendTitle legend = chart.getLegend();
        if (legend != null) {
            legend.setBackgroundPaint(to.background());
            legend.setItemPaint(to.label());
        }
        if (from != to) {
            for (int r = 0; r < plot.getRendererCount(); r++) {
                org.jfree.chart.renderer.xy.XYItemRenderer renderer = plot.getRenderer(r);
                if (renderer == null || plot.getDataset(r) == null) {
                    continue;
                }
                for (int s = 0; s < plot.getDataset(r).getSeriesCount(); s++) {
                    if (renderer.getSeriesPaint(s) instanceof java.awt.Color colour) {
                        renderer.setSeriesPaint(s, to.series(colour));
                    }
                }
            }
        }
    }

    private static void style(ValueAxis axis, ChartTheme theme) {
        if (axis == null) {
            return;
        }
        axis.setLabelPaint(theme.label());
        axis.setTickLabelPaint(theme.label());
        axis.setAxisLinePaint(theme.grid());
        axis.setTickMarkPaint(theme.grid());
    }

    /** {@code chart} drawn into a new image of {@code width} x {@code height} pixels. */
    public static BufferedImage draw(JFreeChart chart, int width, int height) {
        return stack(List.of(chart), width, height);
    }

    /**
     * {@code charts} drawn one below the other into one image of {@code width} x {@code height}
     * pixels, each in an equal share of the height (the last takes what rounding leaves).
     */
    public static BufferedImage stack(List<JFreeChart> charts, int width, int height) {
        return stack(charts, width, height, ChartTheme.DARK);
    }

    /** As {@link #stack(List, int, int)}, on {@code theme}'s background. */
    public static BufferedImage stack(List<JFreeChart> charts, int width, int height, ChartTheme theme) {
        if (charts.isEmpty() || width < 1 || height < charts.size()) {
            throw new IllegalArgumentException(charts.size() + " charts cannot share " + width + " x " + height + " pixels");
        }
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setPaint(theme.background());
            g.fillRect(0, 0, width, height);
            int share = height / charts.size();
            for (int i = 0; i < charts.size(); i++) {
                int top = i * share;
                int panelHeight = i == charts.size() - 1 ? height - top : share;
                charts.get(i).draw(g, new Rectangle2D.Double(0, top, width, panelHeight));
            }
        } finally {
            g.dispose();
        }
        return image;
    }

    /** Writes {@code image} to {@code file} as a PNG, atomically. */
    public static void writePng(Path file, BufferedImage image) throws IOException {
        ByteArrayOutputStream png = new ByteArrayOutputStream();
        ImageIO.write(image, "png", png);
        AtomicFiles.write(file, png.toByteArray());
    }
}
