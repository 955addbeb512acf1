package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.render.MapPainter;
import net.geneticreanimation.render.MapProjection;
import net.geneticreanimation.render.RunMap;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code plot --map}: a map-elites run's map as a PNG, each cell as its archive file says; bad input refused in one line. */
class MapPlotTest {
    private static final String[] OPTIONS = {"--algorithm", "map-elites", "--seed", "6", "--population", "10",
            "--generations", "3", "--lifespan", "1500", "--threads", "2"};
    @TempDir
    static Path shared;
    @TempDir
    Path temp;
    private static Path map;
    private static Path ga;

    @BeforeAll
    static void runs() {
        map = SmallRuns.evolve(OPTIONS).into(shared.resolve("map"));
        ga = SmallRuns.run(SmallRuns.config(2, 4, 60, 1), shared.resolve("ga"));
    }

    /** Each cell of {@code png} is the colour of its elite's fitness in the archive of {@code generation}, or empty. */
    private static void assertCellsAsTheFileSays(Path png, int generation, int x, int y) throws Exception {
        BufferedImage image = ImageIO.read(png.toFile());
        EliteMap archive = EliteMap.read(map.resolve(RunFolder.archiveFileName(generation)));
        MapProjection projection = RunMap.project(archive, x, y, "px");
        int filled = 0;
        for (int row = 0; row < projection.grid().rows(); row++) {
            for (int column = 0; column < projection.grid().columns(); column++) {
                Rectangle cell = MapPainter.cellBounds(projection.grid(), image.getWidth(), image.getHeight(),
                        new MapPainter.Cell(column, row));
                double fitness = projection.grid().at(column, row);
                Color expected = Double.isNaN(fitness) ? net.geneticreanimation.render.Palette.PLOT_BACKGROUND
                        : MapPainter.colourOf(projection.grid(), fitness);
                assertThat(new Color(image.getRGB((int) cell.getCenterX(), (int) cell.getCenterY())))
                        .as("cell (%d, %d)", column, row).isEqualTo(expected);
                filled += Double.isNaN(fitness) ? 0 : 1;
            }
        }
        assertThat(filled).isPositive();
    }

    @Test
    void theNewestMapIsDrawnCellByCellAsItsArchiveSays() throws Exception {
        Path png = temp.resolve("map.png");
        var result = GeneticReanimation.run("plot", "--map", map.toString(), "--out", png.toString());
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains("generation 2");
        BufferedImage image = ImageIO.read(png.toFile());
        assertThat(image.getWidth()).isEqualTo(MapPlot.DEFAULT_WIDTH);
        assertThat(image.getHeight()).isEqualTo(MapPlot.DEFAULT_HEIGHT);
        assertCellsAsTheFileSays(png, 2, 0, 1);
    }

    @Test
    void aGenerationAndTheDescriptorsSwapped() throws Exception {
        EliteMap archive = EliteMap.read(map.resolve(RunFolder.archiveFileName(0)));
        Path png = temp.resolve("swapped.png");
        var result = GeneticReanimation.run("plot", "--map", map.toString(), "--generation", "0", "--x",
                archive.descriptors().get(1), "--y", archive.descriptors().get(0), "--width", "500", "--height", "400",
                "--out", png.toString());
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertCellsAsTheFileSays(png, 0, 1, 0);
    }

    @Test
    void aRunWithoutAMapIsRefusedInOneLine() {
        Path png = temp.resolve("ga.png");
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation plot: " + ga + " is not a map-elites run (its algorithm is ga):"
                + " plot --map draws the map a map-elites run keeps (see 'genetic-reanimation plot --help')", png,
                "plot", "--map", ga.toString(), "--out", png.toString());
    }

    @Test
    void badChoicesAreRefusedInOneLineAndNothingIsWritten() throws Exception {
        Path png = temp.resolve("bad.png");
        String names = String.join(", ", EliteMap.read(map.resolve(RunFolder.archiveFileName(2))).descriptors());
        String first = names.split(", ")[0];
        String[][] cases = {
                {"--x: the run's map has no descriptor 'wings'; its descriptors are " + names, "--x", "wings"},
                {"--x and --y name one descriptor, " + first + "; the map needs two", "--x", first, "--y", first},
                {"--generation must be in 0..2 (the run's generations so far), was 3", "--generation", "3"},
                {"--width must be in 16..8000 pixels, was 9", "--width", "9"},
        };
        for (String[] bad : cases) {
            String[] args = new String[bad.length + 4];
            args[0] = "plot";
            args[1] = "--map";
            args[2] = map.toString();
            System.arraycopy(bad, 1, args, 3, bad.length - 1);
            args[args.length - 2] = "--out";
            args[args.length - 1] = png.toString();
            GeneticReanimation.assertRefusedInOneLine("genetic-reanimation plot: " + bad[0] + " (see 'genetic-reanimation plot --help')", png, args);
        }
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation plot: --generation, --x and --y go with --map (see 'genetic-reanimation plot --help')",
                png, "plot", map.toString(), "--x", first, "--out", png.toString());
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation plot: --map draws one run folder's map, was"
                + " given 2 (see 'genetic-reanimation plot --help')", png, "plot", "--map", map.toString(), ga.toString(), "--out", png.toString());
        // Into the run folder, which only its run writes.
        Path inside = map.resolve("map.png");
        var result = GeneticReanimation.run("plot", "--map", map.toString(), "--out", inside.toString());
        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().strip()).doesNotContain("\n").contains("is in the run folder");
        assertThat(inside).doesNotExist();
    }
}
