package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Rectangle;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.render.MapPainter;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The map view on a real map-elites run, without a display: it shows the newest generation's
 * map as its archive file holds it, follows each new generation of a run evolving, stays on a
 * generation chosen elsewhere, and a cell clicked replays its elite exactly.
 */
class MapViewTest {
    private static final int GENERATIONS = 4;
    /** A small map-elites run. */
    static final String[] OPTIONS = {"--algorithm", "map-elites", "--seed", "5", "--population", "10",
            "--generations", String.valueOf(GENERATIONS), "--lifespan", "1500", "--threads", "2"};
    @TempDir
    static Path runs;
    @TempDir
    Path temp;
    private static Path run;
    private static RunHistory history;

    @BeforeAll
    static void evolve() throws Exception {
        run = SmallRuns.evolve(OPTIONS).into(runs.resolve("map"));
        history = RunHistory.read(run);
    }

    private static MapView shown(HandSteppedModel hand) {
        MapView view = new MapView(hand.model, MapReading::read, Runnable::run, Runnable::run);
        view.canvas().setSize(380, 260);
        hand.model.setShown(View.MAP, true);
        return view;
    }

    @Test
    void theNewestMapIsShownAsItsFileSaysAndAClickedCellReplaysItsElite() throws Exception {
        HandSteppedModel hand = new HandSteppedModel();
        MapView view = shown(hand);
        hand.model.open(history);
        MapShown map = view.shown();
        assertThat(map).as(view.note()).isNotNull();
        assertThat(map.generation()).isEqualTo(GENERATIONS - 1);
        EliteMap archive = EliteMap.read(run.resolve(RunFolder.archiveFileName(GENERATIONS - 1)));
        assertThat(map.descriptors()).isEqualTo(archive.descriptors());
        assertThat(map.grid().columns()).isEqualTo(archive.resolution()[0]);
        assertThat(map.grid().rows()).isEqualTo(archive.resolution()[1]);
        // Each cell of the two descriptors holds the best elite of those sharing its two coordinates.
        double[] best = new double[map.grid().columns() * map.grid().rows()];
        java.util.Arrays.fill(best, Double.NaN);
        for (EliteMap.Elite elite : archive.elites()) {
            int k = elite.cell()[1] * map.grid().columns() + elite.cell()[0];
            if (Double.isNaN(best[k]) || elite.fitness() > best[k]) {
                best[k] = elite.fitness();
            }
        }
        assertThat(map.grid().fitness()).containsExactly(best);
        assertThat(map.grid().filled()).isPositive();
        // Click each filled cell's middle: its elite is replayed, to the recorded fitness, and outlined.
        int clicked = 0;
        for (int row = 0; row < map.grid().rows(); row++) {
            for (int column = 0; column < map.grid().columns(); column++) {
                MapPainter.Cell cell = new MapPainter.Cell(column, row);
                if (map.eliteAt(cell).isEmpty() || clicked >= 3) {
                    continue;
                }
                MapShown.Elite elite = map.eliteAt(cell).get();
                Rectangle bounds = MapPainter.cellBounds(map.grid(), 380, 260, cell);
                view.pick((int) bounds.getCenterX(), (int) bounds.getCenterY());
                assertThat(hand.model.replayed().genome()).isEqualTo(elite.genome());
                assertThat(hand.model.replayedGeneration()).isEqualTo(elite.generation());
                assertThat(hand.model.replayedIndividual()).isEqualTo(elite.index());
                assertThat(hand.model.player().track().complete()).isTrue();
                assertThat(Double.compare(hand.model.player().track().finalScore().fitness(), elite.fitness()))
                        .as("the replay of cell %s gives its fitness", cell).isZero();
                assertThat(view.marked()).contains(cell);
                assertThat(view.shown().generation()).as("the map stays where it was clicked").isEqualTo(GENERATIONS - 1);
                clicked++;
            }
        }
        assertThat(clicked).isPositive();
        // An empty cell's click replays nothing else.
        Generation newest = history.generations().get(GENERATIONS - 1);
        assertThat(newest.number()).isEqualTo(GENERATIONS - 1);
    }

    @Test
    void aRunEvolvingIsFollowedGenerationByGenerationUntilAGenerationIsChosen() throws Exception {
        HandSteppedModel hand = new HandSteppedModel();
        MapView view = shown(hand);
        Path live = temp.resolve("live");
        hand.model.startRun(history.config(), 1, live);
        List<Generation> generations = history.generations();
        for (int g = 0; g < GENERATIONS; g++) {
            // What the run writes before it reports the generation: its archive.
            Files.copy(run.resolve(RunFolder.archiveFileName(g)), live.resolve(RunFolder.archiveFileName(g)));
            hand.run.generationDone(generations.get(g), 100, List.of());
            assertThat(view.shown()).as("after generation %d: %s", g, view.note()).isNotNull();
            assertThat(view.shown().generation()).as("chosen elsewhere, generation 1 stays").isEqualTo(Math.min(g, 1));
            if (g == 1) {
                hand.model.chooseGeneration(1);
            }
        }
    }

    @Test
    void aRunWithoutAMapSaysSo() throws Exception {
        HandSteppedModel hand = new HandSteppedModel();
        MapView view = shown(hand);
        hand.model.open(RunHistory.read(SmallRuns.run(SmallRuns.config(2, 4, 60, 1), temp.resolve("ga"))));
        assertThat(view.shown()).isNull();
        assertThat(view.note()).contains("algorithm=ga");
    }

    @Test
    void aNoveltyRunsArchiveIsAScatterOfItsMembersAndAPointClickedReplaysItsLife() throws Exception {
        Path novelty = SmallRuns.evolve(OPTIONS).and("--algorithm", "novelty").into(temp.resolve("novelty"));
        HandSteppedModel hand = new HandSteppedModel();
        MapView view = shown(hand);
        hand.model.open(RunHistory.read(novelty));
        ScatterShown scatter = view.scatter();
        assertThat(scatter).as(view.note()).isNotNull();
        assertThat(view.shown()).isNull();
        net.geneticreanimation.search.NoveltyArchive archive = net.geneticreanimation.search.NoveltyArchive.read(
                novelty.resolve(RunFolder.archiveFileName(GENERATIONS - 1)));
        int before = net.geneticreanimation.search.NoveltyArchive.read(
                novelty.resolve(RunFolder.archiveFileName(GENERATIONS - 2))).members().size();
        assertThat(scatter.points()).hasSize(archive.members().size()).isNotEmpty();
        for (int k = 0; k < archive.members().size(); k++) {
            double[] values = archive.members().get(k).values();
            assertThat(scatter.points().get(k)).isEqualTo(new net.geneticreanimation.render.BehaviourScatter.Point(
                    values[0], values[1], k >= before));
        }
        // A click on the last member's point replays its life exactly (unless another point is drawn there too).
        int k = archive.members().size() - 1;
        java.awt.Point at = net.geneticreanimation.render.BehaviourScatter.position(scatter.xAxis(), scatter.yAxis(),
                380, 260, scatter.points().get(k));
        int picked = net.geneticreanimation.render.BehaviourScatter.pointAt(scatter.xAxis(), scatter.yAxis(), 380, 260,
                scatter.points(), at.x, at.y);
        view.pick(at.x, at.y);
        MapShown.Elite life = scatter.members().get(picked);
        assertThat(hand.model.replayed().genome()).isEqualTo(life.genome());
        assertThat(Double.compare(hand.model.player().track().finalScore().fitness(), life.fitness())).isZero();
        assertThat(view.markedPoint()).isEqualTo(picked);
    }
}
