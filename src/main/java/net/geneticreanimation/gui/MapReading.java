package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.render.MapProjection;
import net.geneticreanimation.render.RunMap;
import net.geneticreanimation.search.EliteMap;

/**
 * The map view's reading of a run folder: the archive of a generation ({@link RunMap}), and for
 * each cell shown the generation and position whose life made its elite, found among the run's
 * generations by its genome and fitness (the first to hold it), so that a click replays it as
 * that generation ran it.
 * Stateless.
 */
final class MapReading {
    private MapReading() {
    }

    /** See {@link MapView.Reader#read}; {@code generations} are the run's, oldest first. */
    static Optional<MapShown> read(Path folder, RunConfig config, List<Generation> generations, int generation, int x,
                                   int y) throws IOException, InputFileException {
        if (!RunMap.keepsAMap(config)) {
            return Optional.empty();
        }
        EliteMap map = RunMap.read(folder, generation);
        int along = x < 0 ? 0 : x;
        int up = y < 0 ? (along == 1 ? 0 : 1) : y;
        MapProjection projection = RunMap.project(map, along, up, config.physics().task().unit());
        List<EliteMap.Elite> elites = map.elites();
        int[] shown = projection.elite();
        // The cells' elites wanted, by genome; each found in the first generation that holds it with its
        // fitness: the one whose life made it (a later one may carry it on with its score).
        Map<Genome, List<Integer>> wanted = new HashMap<>();
        for (int k = 0; k < shown.length; k++) {
            if (shown[k] >= 0) {
                wanted.computeIfAbsent(elites.get(shown[k]).genome(), key -> new ArrayList<>()).add(k);
            }
        }
        MapShown.Elite[] found = new MapShown.Elite[shown.length];
        int missing = (int) Arrays.stream(shown).filter(e -> e >= 0).count();
        for (int g = 0; g < generations.size() && generations.get(g).number() <= generation && missing > 0; g++) {
            Generation candidate = generations.get(g);
            List<Individual> individuals = candidate.individuals();
            for (int i = 0; i < individuals.size() && missing > 0; i++) {
                List<Integer> cells = wanted.get(individuals.get(i).genome());
                if (cells == null) {
                    continue;
                }
                for (int k : cells) {
                    EliteMap.Elite elite = elites.get(shown[k]);
                    if (found[k] == null && Double.compare(individuals.get(i).fitness(), elite.fitness()) == 0) {
                        found[k] = new MapShown.Elite(candidate.number(), i, elite.genome(), elite.fitness());
                        missing--;
                    }
                }
            }
        }
        if (missing > 0) {
            throw new InputFileException(RunMap.file(folder, generation),
                    1, missing + " of its elites are in no generation up to " + generation + " of the run");
        }
        return Optional.of(new MapShown(generation, map.descriptors(), along, up, projection.grid(),
                Arrays.asList(found), RunMap.caption(generation, map)));
    }
}
