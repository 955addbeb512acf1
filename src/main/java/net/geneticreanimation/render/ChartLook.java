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
        chart.setBackgroundPaint(Palette.BACKGROUND);
        TextTitle text = chart.getTitle();
        if (text != null) {
            text.setPaint(Palette.LABEL);
        }
        plot.setBackgroundPaint(Palette.PLOT_BACKGROUND);
        plot.setDomainGridlinePaint(Palette.GRID);
        plot.setRangeGridlinePaint(Palette.GRID);
        plot.setOutlinePaint(Palette.GRID);
        for (int i = 0; i < plot.getRangeAxisCount(); i++) {
            style(plot.getRangeAxis(i));
        }
        style(plot.getDomainAxis());
        LegendTitle legend = chart.getLegend();
        legend.setBackgroundPaint(Palette.BACKGROUND);
        legend.setItemPaint(Palette.LABEL);
        return chart;
    }

    private static void style(ValueAxis axis) {
        if (axis == null) {
            return;
        }
        axis.setLabelPaint(Palette.LABEL);
        axis.setTickLabelPaint(Palette.LABEL);
        axis.setAxisLinePaint(Palette.GRID);
        axis.setTickMarkPaint(Palette.GRID);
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
        if (charts.isEmpty() || width < 1 || height < charts.size()) {
            throw new IllegalArgumentException(charts.size() + " charts cannot share " + width + " x " + height + " pixels");
        }
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setPaint(Palette.BACKGROUND);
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
