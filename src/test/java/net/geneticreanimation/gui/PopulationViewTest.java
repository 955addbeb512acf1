package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Arrays;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.render.Histogram;
import net.geneticreanimation.render.PopulationPainter;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The population at a glance on generations of 100 and of 1000: the histogram counts every
 * individual, the grid and the table list them fittest first, each its own body, and a row or
 * a thumbnail picked replays that individual. Prints how long the grid of 1000 takes to draw
 * (docs/performance.md); it asserts no time. No display needed.
 */
class PopulationViewTest {
    @TempDir
    static Path runs;
    private static RunHistory hundred;
    private static RunHistory thousand;
    private static RunHistory evolving;

    @BeforeAll
    static void evolve() throws Exception {
        hundred = RunHistory.read(SmallRuns.run(SmallRuns.settings("seed=7", "population=100", "generations=1",
                "lifespan=60"), runs.resolve("hundred")));
        thousand = RunHistory.read(SmallRuns.run(SmallRuns.settings("seed=8", "population=1000", "generations=1",
                "lifespan=60"), runs.resolve("thousand")));
        evolving = RunHistory.read(SmallRuns.run(SmallRuns.settings("body=quadruped", "evolve-body=true", "seed=9",
                "population=100", "generations=1", "lifespan=60"), runs.resolve("evolving")));
    }

    private static PopulationView shown(HandSteppedModel hand, RunHistory history) {
        PopulationView view = new PopulationView(hand.model);
        hand.model.open(history);
        hand.model.setShown(View.POPULATION, true);
        return view;
    }

    @Test
    void aHundredAreCountedSortedAndPickedExactly() {
        everyoneIsListedSortedAndPickable(hundred, 100);
    }

    @Test
    void aThousandAreCountedSortedAndTheirGridIsDrawn() {
        PopulationView view = everyoneIsListedSortedAndPickable(thousand, 1000);
        int width = 5 * PopulationPainter.CELL_WIDTH;
        BufferedImage grid = PopulationGrid.draw(view.rows(), width, 0);
        assertThat(grid.getHeight()).isEqualTo(200 * PopulationPainter.CELL_HEIGHT);
        // Timed after a first drawing (class loading, fonts): the whole grid, then what a view of 5 x 6 draws.
        long start = System.nanoTime();
        PopulationGrid.draw(view.rows(), width, 0);
        long whole = System.nanoTime() - start;
        BufferedImage sight = new BufferedImage(width, 6 * PopulationPainter.CELL_HEIGHT, BufferedImage.TYPE_INT_RGB);
        start = System.nanoTime();
        java.awt.Graphics2D g = sight.createGraphics();
        g.setClip(0, 0, width, 6 * PopulationPainter.CELL_HEIGHT);
        PopulationPainter.paintGrid(g, width, view.rows().cells(), 0);
        g.dispose();
        long inSight = System.nanoTime() - start;
        System.out.printf(java.util.Locale.ROOT, "population grid of 1000 thumbnails, %d px wide: whole %.1f ms,"
                + " the 30 in sight %.2f ms%n", width, whole / 1e6, inSight / 1e6);
    }

    @Test
    void anEvolvingBodysThumbnailsAreEachItsOwnBody() {
        PopulationView view = everyoneIsListedSortedAndPickable(evolving, 100);
        long distinct = view.rows().cells().stream().map(PopulationPainter.Cell::body).distinct().count();
        assertThat(distinct).as("distinct bodies among 100").isGreaterThan(50);
        assertThat(view.table().getColumnCount()).isEqualTo(5);
        assertThat(view.table().getColumnName(4)).isEqualTo("body size");
        assertThat(String.valueOf(view.table().getValueAt(0, 4))).matches("x\\d\\.\\d\\d");
    }

    private static PopulationView everyoneIsListedSortedAndPickable(RunHistory history, int population) {
        HandSteppedModel hand = new HandSteppedModel();
        PopulationView view = shown(hand, history);
        Generation generation = hand.model.generations().get(0);
        PopulationRows rows = view.rows();
        assertThat(rows.size()).isEqualTo(population);
        double[] fitness = rows.fitness();
        for (int k = 1; k < fitness.length; k++) {
            if (!Double.isNaN(fitness[k])) {
                assertThat(fitness[k]).as("rank %d after rank %d", k, k - 1).isLessThanOrEqualTo(fitness[k - 1]);
            }
        }
        assertThat(rows.indexAt(0)).isEqualTo(generation.bestIndex());
        Histogram histogram = Histogram.of(fitness, 20);
        assertThat(histogram.finite() + histogram.failed()).isEqualTo(population);
        assertThat(Arrays.stream(histogram.counts()).sum()).isEqualTo(histogram.finite());
        // A row of the table picked: that individual is replayed, and the grid outlines it.
        int rank = population / 2;
        view.table().setRowSelectionInterval(rank, rank);
        assertThat(hand.model.replayedIndividual()).isEqualTo(rows.indexAt(rank));
        assertThat(hand.model.replayed().genome()).isEqualTo(generation.individuals().get(rows.indexAt(rank)).genome());
        assertThat(hand.model.player().track().complete()).isTrue();
        assertThat(Double.compare(hand.model.player().track().finalScore().fitness(),
                generation.individuals().get(rows.indexAt(rank)).fitness())).isZero();
        // Replayed to its end, its gait is known and shown in its row; the others' are not yet.
        hand.playToEnd(100_000);
        assertThat(net.geneticreanimation.sim.Gait.NAMES).contains(view.gaitOf(rank));
        assertThat(view.table().getValueAt(rank, 3)).isEqualTo(view.gaitOf(rank));
        assertThat(view.gaitOf(rank == 0 ? 1 : 0)).isEmpty();
        return view;
    }
}
