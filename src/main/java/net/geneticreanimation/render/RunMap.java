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
import net.geneticreanimation.search.Archives;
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
        } catch (Archives.Unreadable e) {
            throw new InputFileException(file, e.line(), e.problem());
        }
    }

    /** {@code map} seen over its descriptors {@code x} and {@code y} (positions in its list), fitness in {@code unit}. */
    public static MapProjection project(EliteMap map, int x, int y, String unit) {
        List<DescriptorAxis> axes = new ArrayList<>();
        for (int d = 0; d < map.descriptors().size(); d++) {
            axes.add(axis(map.descriptors().get(d), map.low()[d], map.high()[d]));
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

    /** The axis of descriptor {@code key} over {@code low} to {@code high}, named with its unit ("turns, rev"). */
    public static DescriptorAxis axis(String key, double low, double high) {
        String name = Descriptor.ofKey(key).map(known -> key + ", " + known.unit()).orElse(key);
        return new DescriptorAxis(name, low, high);
    }

    /** The axis of descriptor {@code key} over its declared range. */
    public static DescriptorAxis axis(String key) {
        Descriptor known = Descriptor.ofKey(key).orElseThrow(() -> new IllegalArgumentException(
                "no descriptor " + key));
        return axis(key, known.low(), known.high());
    }

    /** "generation 4: 37 of 100 cells (37 %), QD-score 1234.5". */
    public static String caption(int generation, EliteMap map) {
        return String.format(Locale.ROOT, "generation %d: %d of %d cells (%.0f %%), QD-score %.1f", generation,
                map.elites().size(), map.cells(), 100 * map.coverage(), map.qdScore());
    }
}
