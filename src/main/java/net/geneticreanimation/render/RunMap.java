package net.geneticreanimation.render;

import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.evolution.Algorithm;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.sim.Descriptor;

/**
 * A map-elites run's map of one generation as the window and {@code plot --map} draw it: the
 * archive read from the run folder, seen over two of its descriptors, and its caption. Stateless.
 */
public final class RunMap {
    private RunMap() {
    }

    /** Whether {@code config}'s run keeps a map. */
    public static boolean keepsAMap(RunConfig config) {
        return config.ga().algorithm() == Algorithm.MAP_ELITES;
    }

    /** The file of the archive after generation {@code generation}. */
    public static Path file(Path folder, int generation) {
        return folder.resolve(RunFolder.archiveFileName(generation));
    }

    /** The archive after generation {@code generation} of the run in {@code folder}. */
    public static EliteMap read(Path folder, int generation) throws IOException, InputFileException {
        Path file = file(folder, generation);
        try {
            return EliteMap.read(file);
        } catch (NoSuchFileException e) {
            throw new InputFileException(file, 1, "is missing: a map-elites run keeps its map after each generation"
                    + " here");
        } catch (EliteMap.Malformed e) {
            throw new InputFileException(file, e.line(), e.problem());
        }
    }

    /** {@code map} seen over its descriptors {@code x} and {@code y} (positions in its list), fitness in {@code unit}. */
    public static MapProjection project(EliteMap map, int x, int y, String unit) {
        List<DescriptorAxis> axes = new ArrayList<>();
        for (int d = 0; d < map.descriptors().size(); d++) {
            String key = map.descriptors().get(d);
            String name = Descriptor.ofKey(key).map(known -> key + ", " + known.unit()).orElse(key);
            axes.add(new DescriptorAxis(name, map.low()[d], map.high()[d]));
        }
        List<EliteMap.Elite> elites = map.elites();
        List<int[]> cells = new ArrayList<>();
        double[] fitness = new double[elites.size()];
        for (int e = 0; e < elites.size(); e++) {
            cells.add(elites.get(e).cell());
            fitness[e] = elites.get(e).fitness();
        }
        return MapProjection.of(axes, map.resolution(), cells, fitness, x, y, unit);
    }

    /** "generation 4: 37 of 100 cells (37 %), QD-score 1234.5". */
    public static String caption(int generation, EliteMap map) {
        return String.format(Locale.ROOT, "generation %d: %d of %d cells (%.0f %%), QD-score %.1f", generation,
                map.elites().size(), map.cells(), 100 * map.coverage(), map.qdScore());
    }
}
