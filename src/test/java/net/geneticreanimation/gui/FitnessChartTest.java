package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.render.ChartTheme;
import net.geneticreanimation.render.Palette;
import net.geneticreanimation.sim.ReplayTrackTest;
import net.geneticreanimation.testing.Pixels;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.plot.XYPlot;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class FitnessChartTest {
    private static Generation generation(int number, Score... scores) {
        List<Individual> individuals = new ArrayList<>();
        for (Score score : scores) {
            individuals.add(new Individual(ReplayTrackTest.genome(number), score));
        }
        return new Generation(number, individuals);
    }

    private static FitnessChart chartOf(Generation... generations) {
        FitnessChart chart = new FitnessChart();
        chart.clear(3);
        for (Generation g : generations) {
            chart.add(g);
        }
        return chart;
    }

    /** The chart's 800 x 400 picture without the legend below the plot, whose key repeats each marker. */
    private static final Rectangle PLOT = new Rectangle(0, 0, 800, 370);

    @Test
    void theChartDrawsMaxMeanAndMinInTheirColours() {
        FitnessChart chart = chartOf(
                generation(0, Score.of(-50), Score.of(10), Score.of(100)),
                generation(1, Score.of(-20), Score.of(60), Score.of(200)),
                generation(2, Score.of(0), Score.of(150), Score.of(300)));

        BufferedImage image = chart.render(800, 400);

        assertThat(chart.generations()).isEqualTo(3);
        assertThat(Pixels.solidBlocks(image, PLOT, Palette.MAX, 4)).as("max markers").isEqualTo(3);
        assertThat(Pixels.count(image, Palette.MEAN, 0)).as("mean").isGreaterThan(50);
        assertThat(Pixels.count(image, Palette.MIN, 0)).as("min").isGreaterThan(50);
    }

    @Test
    void theMaxLineLiesAboveTheMinLine() {
        BufferedImage image = chartOf(
                generation(0, Score.of(-500), Score.of(500)),
                generation(1, Score.of(-500), Score.of(500))).render(800, 400);

        assertThat(averageRow(image, Palette.MAX)).isLessThan(averageRow(image, Palette.MIN));
    }

    @Test
    void theTooltipNamesTheGenerationUnderThePointerWithItsFitness() {
        List<Generation> run = new ArrayList<>();
        for (int g = 0; g < 300; g++) {
            run.add(g == 200 ? generation(g, Score.failure(), Score.failure())
                    : generation(g, Score.of(g), Score.of(g + 0.5), Score.failure()));
        }
        FitnessChart chart = chartOf(run.toArray(Generation[]::new));
        ChartPanel panel = chart.component(number -> { });
        panel.setSize(800, 300);
        BufferedImage screen = new BufferedImage(800, 300, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = screen.createGraphics();
        panel.paint(g);
        g.dispose();

        assertThat(panel.getToolTipText(pointerAt(panel, chart, 117)))
                .isEqualTo("generation 117: max 117.50, mean 117.25, min 117.00 px, 1 failed");
        assertThat(panel.getToolTipText(pointerAt(panel, chart, 200))).isEqualTo("generation 200: every animal failed");
        assertThat(panel.getToolTipText(pointerAt(panel, chart, 299))).startsWith("generation 299: ");
        assertThat(panel.getToolTipText(new MouseEvent(panel, MouseEvent.MOUSE_MOVED, 0, 0, 1, 150, 0, false)))
                .as("left of generation 0").isNull();
    }

    private static MouseEvent pointerAt(ChartPanel panel, FitnessChart chart, int generation) {
        XYPlot plot = chart.chart().getXYPlot();
        int x = (int) Math.round(plot.getDomainAxis().valueToJava2D(generation, panel.getScreenDataArea(),
                plot.getDomainAxisEdge()));
        return new MouseEvent(panel, MouseEvent.MOUSE_MOVED, 0, 0, x, 150, 0, false);
    }

    @Test
    void aGenerationWhoseWormsAllFailedHasABarButNoFitnessPoint() {
        FitnessChart chart = chartOf(
                generation(0, Score.of(1), Score.of(2)),
                generation(1, Score.failure(), Score.failure()),
                generation(2, Score.of(3), Score.of(4)));

        BufferedImage image = chart.render(800, 400);

        assertThat(Pixels.solidBlocks(image, PLOT, Palette.MAX, 4)).isEqualTo(2);
        assertThat(Pixels.count(image, Palette.FAILED, 40)).as("failed bar").isGreaterThan(100);
    }

    @Test
    void theChartIsExportedAsAPng(@TempDir Path folder) throws IOException {
        Path file = folder.resolve("chart.png");

        chartOf(generation(0, Score.of(1), Score.of(2))).writePng(file, 640, 320, "run", ChartTheme.DARK);

        BufferedImage read = ImageIO.read(file.toFile());
        assertThat(read.getWidth()).isEqualTo(640);
        assertThat(read.getHeight()).isEqualTo(320);
        assertThat(Files.list(folder)).containsExactly(file);
    }

    @Test
    void eachGenerationsSpreadIsShownAsBandsAroundItsMedian() {
        FitnessChart chart = chartOf(generation(0, Score.of(1), Score.of(2), Score.of(3), Score.of(4), Score.of(5)));
        org.jfree.data.xy.YIntervalSeriesCollection bands = chart.plot().bands();
        assertThat(bands.getYValue(0, 0)).as("median").isEqualTo(3);
        assertThat(bands.getStartYValue(0, 0)).as("10 %").isEqualTo(1.4, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(bands.getEndYValue(1, 0)).as("75 %").isEqualTo(4);
        BufferedImage image = chart.render(800, 400);
        assertThat(Pixels.count(image, PLOT, Palette.BAND, 90)).as("the bands are drawn").isGreaterThan(0);
    }

    @Test
    void aLightExportLeavesTheWindowsChartAsItIs(@TempDir Path folder) throws IOException {
        FitnessChart chart = chartOf(generation(0, Score.of(1), Score.of(2)), generation(1, Score.of(2), Score.of(3)));
        Path file = folder.resolve("light.png");

        chart.writePng(file, 640, 320, "for print", ChartTheme.LIGHT);

        BufferedImage light = ImageIO.read(file.toFile());
        assertThat(light.getRGB(1, 1) & 0xFFFFFF).isEqualTo(0xFFFFFF);
        assertThat(Pixels.solidBlocks(light, new Rectangle(0, 0, 640, 280), ChartTheme.LIGHT.series(Palette.MAX), 4))
                .as("the max markers, darkened; the legend below left out").isEqualTo(2);
        BufferedImage shown = chart.render(800, 400);
        assertThat(shown.getRGB(1, 1) & 0xFFFFFF).isEqualTo(Palette.BACKGROUND.getRGB() & 0xFFFFFF);
        assertThat(Pixels.solidBlocks(shown, PLOT, Palette.MAX, 4)).as("still the window's colours").isEqualTo(2);
    }

    /** The exported chart, dark or light, carries no marker of the generation replayed: its pixels are the unmarked chart's. */
    @Test
    void anExportedChartCarriesNoMarkerInEitherTheme(@TempDir Path temp) throws IOException {
        for (ChartTheme theme : ChartTheme.values()) {
            FitnessChart chart = chartOf(generation(0, Score.of(1), Score.of(5)), generation(1, Score.of(2), Score.of(9)),
                    generation(2, Score.of(3), Score.of(12)));
            Path unmarked = temp.resolve("unmarked-" + theme + ".png");
            chart.writePng(unmarked, 640, 320, "run", theme);
            chart.select(1);
            Path marked = temp.resolve("marked-" + theme + ".png");
            chart.writePng(marked, 640, 320, "run", theme);
            chart.writePng(temp.resolve("again-" + theme + ".png"), 640, 320, "run", theme);

            assertThat(pixelsOf(marked)).as(theme + " export").isEqualTo(pixelsOf(unmarked));
            assertThat(pixelsOf(temp.resolve("again-" + theme + ".png"))).as(theme + " second export")
                    .isEqualTo(pixelsOf(unmarked));
            assertThat(chart.plot().plot().getDomainMarkers(org.jfree.chart.ui.Layer.BACKGROUND))
                    .as("the window's chart keeps its marker").hasSize(1);
        }
    }

    private static int[] pixelsOf(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    private static double averageRow(BufferedImage image, Color colour) {
        long sum = 0;
        int count = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if (Pixels.near(image.getRGB(x, y), colour, 0)) {
                    sum += y;
                    count++;
                }
            }
        }
        assertThat(count).isPositive();
        return (double) sum / count;
    }
}
