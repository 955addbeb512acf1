package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.Color;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.Optional;
import net.geneticreanimation.testing.Pixels;
import org.junit.jupiter.api.Test;

/**
 * The heat map of a map of elites, drawn headless: each filled cell in its fitness's colour,
 * empty cells in the plot's background, row 0 at the bottom, the picked cell outlined, the
 * colour scale beside it; and the picking geometry, which finds under every pixel the cell
 * drawn there.
 */
class MapPainterTest {
    private static final DescriptorAxis AIRBORNE = new DescriptorAxis("airborne share", 0, 1);
    private static final DescriptorAxis HEIGHT = new DescriptorAxis("mean height, px", 0, 40);
    private static final double E = Double.NaN;

    /** 4 columns, 3 rows (row 0 first): the best at (3, 2), the worst at (0, 0), four cells empty. */
    private static FitnessGrid grid() {
        return new FitnessGrid(AIRBORNE, 4, HEIGHT, 3, new double[] {
                10, 20, E, 30,
                E, 50, E, 60,
                E, 70, 80, 110}, "px");
    }

    @Test
    void eachFilledCellIsItsFitnesssColourAndTheEmptyOnesTheBackground() {
        FitnessGrid grid = grid();
        for (int[] size : new int[][] {{380, 300}, {800, 600}, {301, 217}}) {
            BufferedImage image = MapPainter.image(grid, size[0], size[1], "generation 4");
            for (int row = 0; row < 3; row++) {
                for (int column = 0; column < 4; column++) {
                    Rectangle cell = MapPainter.cellBounds(grid, size[0], size[1], new MapPainter.Cell(column, row));
                    double fitness = grid.at(column, row);
                    Color expected = Double.isNaN(fitness) ? Palette.PLOT_BACKGROUND : MapPainter.colourOf((fitness - 10) / 100);
                    int centre = image.getRGB(cell.x + cell.width / 2, cell.y + cell.height / 2);
                    assertThat(new Color(centre)).as("cell (%d, %d) at %s", column, row, cell).isEqualTo(expected);
                    // Most of the cell is that colour (the rest a gap between cells).
                    assertThat(Pixels.count(image, cell, expected, 0)).as("cell (%d, %d)", column, row)
                            .isGreaterThan(cell.width * cell.height * 7 / 10);
                }
            }
        }
    }

    @Test
    void rowZeroIsAtTheBottomAndTheBestIsYellowTheWorstBlue() {
        FitnessGrid grid = grid();
        Rectangle worst = MapPainter.cellBounds(grid, 400, 300, new MapPainter.Cell(0, 0));
        Rectangle best = MapPainter.cellBounds(grid, 400, 300, new MapPainter.Cell(3, 2));
        assertThat(worst.y).isGreaterThan(best.y);
        assertThat(worst.x).isLessThan(best.x);
        Color top = MapPainter.colourOf(1);
        Color bottom = MapPainter.colourOf(0);
        assertThat(top.getRed() + top.getGreen()).isGreaterThan(400);
        assertThat(bottom.getBlue()).isGreaterThan(bottom.getRed()).isGreaterThan(bottom.getGreen() - 1);
        // The scale's colours differ step by step: brighter towards the best.
        double previous = -1;
        for (int k = 0; k <= 10; k++) {
            Color c = MapPainter.colourOf(k / 10.0);
            double light = 0.3 * c.getRed() + 0.59 * c.getGreen() + 0.11 * c.getBlue();
            assertThat(light).as("lightness at %d/10", k).isGreaterThan(previous);
            previous = light;
        }
    }

    @Test
    void theColourScaleBesideTheMapRunsFromTheBestAtItsTopToTheWorst() {
        FitnessGrid grid = grid();
        BufferedImage image = MapPainter.image(grid, 500, 360, null);
        Rectangle plot = MapPainter.plotArea(500, 360);
        Rectangle beside = new Rectangle(plot.x + plot.width + 1, plot.y, 500 - plot.x - plot.width - 1, plot.height / 3);
        assertThat(Pixels.count(image, beside, MapPainter.colourOf(1), 0)).isGreaterThan(10);
        Rectangle low = new Rectangle(beside.x, plot.y + plot.height / 2, beside.width, plot.height / 2);
        assertThat(Pixels.count(image, low, MapPainter.colourOf(0), 8)).isGreaterThan(10);
        // The axes' labels and names are written below and left of the map.
        Rectangle under = new Rectangle(plot.x, plot.y + plot.height + 2, plot.width, MapPainter.BOTTOM - 2);
        Rectangle left = new Rectangle(0, plot.y, plot.x - 2, plot.height);
        assertThat(Pixels.count(image, under, Palette.LABEL, 40)).isGreaterThan(30);
        assertThat(Pixels.count(image, left, Palette.LABEL, 40)).isGreaterThan(30);
    }

    @Test
    void thePickedCellIsOutlined() {
        FitnessGrid grid = grid();
        BufferedImage plain = new BufferedImage(400, 300, BufferedImage.TYPE_INT_RGB);
        BufferedImage marked = new BufferedImage(400, 300, BufferedImage.TYPE_INT_RGB);
        MapPainter.paint(plain.createGraphics(), 400, 300, grid, null, null);
        MapPainter.paint(marked.createGraphics(), 400, 300, grid, null, new MapPainter.Cell(1, 1));
        Rectangle cell = MapPainter.cellBounds(grid, 400, 300, new MapPainter.Cell(1, 1));
        Rectangle around = new Rectangle(cell.x - 2, cell.y - 2, cell.width + 4, cell.height + 4);
        assertThat(Pixels.count(marked, around, MapPainter.MARK, 0))
                .isGreaterThan(2 * (cell.width + cell.height));
        assertThat(Pixels.count(plain, around, MapPainter.MARK, 0)).isZero();
    }

    @Test
    void everyPixelOfTheMapPicksTheCellDrawnThere() {
        for (int[] shape : new int[][] {{4, 3}, {7, 13}, {20, 20}, {1, 1}, {50, 2}}) {
            int columns = shape[0];
            int rows = shape[1];
            FitnessGrid grid = new FitnessGrid(AIRBORNE, columns, HEIGHT, rows, new double[columns * rows], "px");
            for (int[] size : new int[][] {{380, 300}, {301, 217}, {1000, 700}}) {
                Rectangle plot = MapPainter.plotArea(size[0], size[1]);
                int[][] count = new int[columns][rows];
                for (int y = plot.y - 3; y < plot.y + plot.height + 3; y++) {
                    for (int x = plot.x - 3; x < plot.x + plot.width + 3; x++) {
                        Optional<MapPainter.Cell> cell = MapPainter.cellAt(grid, size[0], size[1], x, y);
                        assertThat(cell.isPresent()).as("(%d, %d) in %s", x, y, plot).isEqualTo(plot.contains(x, y));
                        if (cell.isPresent()) {
                            assertThat(MapPainter.cellBounds(grid, size[0], size[1], cell.get()).contains(x, y))
                                    .as("(%d, %d) in the bounds of %s", x, y, cell.get()).isTrue();
                            count[cell.get().column()][cell.get().row()]++;
                        }
                    }
                }
                for (int c = 0; c < columns; c++) {
                    for (int r = 0; r < rows; r++) {
                        Rectangle bounds = MapPainter.cellBounds(grid, size[0], size[1], new MapPainter.Cell(c, r));
                        assertThat(count[c][r]).as("pixels of (%d, %d) in %s", c, r, bounds)
                                .isEqualTo(bounds.width * bounds.height).isPositive();
                    }
                }
            }
        }
    }

    @Test
    void aMapValidatesItself() {
        assertThatThrownBy(() -> new FitnessGrid(AIRBORNE, 0, HEIGHT, 3, new double[0], "px"))
                .hasMessageContaining("a cell at least");
        assertThatThrownBy(() -> new FitnessGrid(AIRBORNE, 2, HEIGHT, 2, new double[3], "px"))
                .hasMessageContaining("need as many values");
        assertThatThrownBy(() -> new FitnessGrid(AIRBORNE, 1, HEIGHT, 1, new double[] {Double.POSITIVE_INFINITY}, "px"))
                .hasMessageContaining("finite or NaN");
        assertThatThrownBy(() -> new DescriptorAxis("x", 1, 1)).hasMessageContaining("low below high");
        FitnessGrid grid = grid();
        assertThat(grid.filled()).isEqualTo(8);
        assertThat(grid.best()).isEqualTo(110);
        assertThat(grid.worst()).isEqualTo(10);
        assertThat(HEIGHT.label(40)).isEqualTo("40");
        assertThat(AIRBORNE.label(0.25)).isEqualTo("0.25");
    }

    @Test
    void anEmptyMapAndOneElite() {
        FitnessGrid empty = new FitnessGrid(AIRBORNE, 3, HEIGHT, 3, new double[] {E, E, E, E, E, E, E, E, E}, "px");
        BufferedImage image = MapPainter.image(empty, 380, 300, "nothing yet");
        Rectangle plot = MapPainter.plotArea(380, 300);
        assertThat(Pixels.count(image, plot, Palette.PLOT_BACKGROUND, 0)).isEqualTo(plot.width * plot.height);
        FitnessGrid one = new FitnessGrid(AIRBORNE, 3, HEIGHT, 3, new double[] {E, E, E, E, -4, E, E, E, E}, "px");
        Rectangle cell = MapPainter.cellBounds(one, 380, 300, new MapPainter.Cell(1, 1));
        assertThat(new Color(MapPainter.image(one, 380, 300, null).getRGB((int) cell.getCenterX(), (int) cell.getCenterY())))
                .isEqualTo(MapPainter.colourOf(1));
    }
}
