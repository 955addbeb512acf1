package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import net.geneticreanimation.evolution.Algorithm;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.render.BehaviourScatter;
import net.geneticreanimation.render.MapProjection;
import net.geneticreanimation.render.RunMap;
import net.geneticreanimation.search.Archives;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.search.NoveltyArchive;

/**
 * The map view's reading of a run folder: the archive of a generation (a map-elites run's
 * {@link RunMap}, or a novelty run's archive), and for
 * each cell shown the generation and position whose life made its elite, found among the run's
 * generations by its genome and fitness (the first to hold it), so that a click replays it as
 * that generation ran it.
 * Stateless.
 */
final class MapReading {
    private MapReading() {
    }

    /** See {@link MapView.Reader#read}; {@code generations} are the run's, oldest first. */
    static Optional<MapView.Shown> read(Path folder, RunConfig config, List<Generation> generations, int generation,
                                        int x, int y) throws IOException, InputFileException {
        if (config.ga().algorithm() == Algorithm.NOVELTY) {
            return Optional.of(novelty(folder, generations, generation, x, y));
        }
        if (!RunMap.keepsAMap(config)) {
            return Optional.empty();
        }
        EliteMap map = RunMap.read(folder, generation);
        int along = x < 0 ? 0 : x;
        int up = y < 0 ? (along == 1 ? 0 : 1) : y;
        MapProjection projection = RunMap.project(map, along, up, config.physics().task().unit());
        List<EliteMap.Elite> elites = map.elites();
        int[] shown = projection.elite();
        List<Genome> genomes = new ArrayList<>();
        double[] fitness = new double[shown.length];
        for (int k = 0; k < shown.length; k++) {
            genomes.add(shown[k] < 0 ? null : elites.get(shown[k]).genome());
            fitness[k] = shown[k] < 0 ? Double.NaN : elites.get(shown[k]).fitness();
        }
        MapShown.Elite[] found = locate(RunMap.file(folder, generation), genomes, fitness, generations, generation);
        return Optional.of(new MapShown(generation, map.descriptors(), along, up, projection.grid(),
                Arrays.asList(found), RunMap.caption(generation, map)));
    }

    /** A novelty run's archive after {@code generation}, its members that entered in it marked newest. */
    private static ScatterShown novelty(Path folder, List<Generation> generations, int generation, int x, int y)
            throws IOException, InputFileException {
        NoveltyArchive archive = readNovelty(folder, generation);
        int before = generation == 0 ? 0 : readNovelty(folder, generation - 1).members().size();
        int along = x < 0 ? 0 : x;
        int up = y < 0 ? (along == 1 ? 0 : 1) : y;
        List<NoveltyArchive.Member> members = archive.members();
        List<BehaviourScatter.Point> points = new ArrayList<>();
        List<Genome> genomes = new ArrayList<>();
        double[] fitness = new double[members.size()];
        for (int k = 0; k < members.size(); k++) {
            double[] values = members.get(k).values();
            points.add(new BehaviourScatter.Point(values[along], values[up], k >= before));
            genomes.add(members.get(k).genome());
            fitness[k] = members.get(k).fitness();
        }
        MapShown.Elite[] found = locate(RunMap.file(folder, generation), genomes, fitness, generations, generation);
        String caption = "generation " + generation + ": an archive of " + members.size() + ", "
                + Math.max(0, members.size() - before) + " new";
        return new ScatterShown(generation, archive.descriptors(), along, up,
                RunMap.axis(archive.descriptors().get(along)), RunMap.axis(archive.descriptors().get(up)), points,
                Arrays.asList(found), caption);
    }

    private static NoveltyArchive readNovelty(Path folder, int generation) throws IOException, InputFileException {
        Path file = RunMap.file(folder, generation);
        try {
            return NoveltyArchive.read(file);
        } catch (java.nio.file.NoSuchFileException e) {
            throw new InputFileException(file, 1, "is missing: a novelty run keeps its archive after each generation"
                    + " here");
        } catch (Archives.Unreadable e) {
            throw new InputFileException(file, e.line(), e.problem());
        }
    }

    /**
     * For each of {@code genomes} (null: none wanted) with its {@code fitness}, the life that made
     * it: the first generation up to {@code generation} that holds it with that fitness (a later
     * one may carry it on with its score), and its position there.
     *
     * @throws InputFileException naming {@code archive} if one is in no generation
     */
    private static MapShown.Elite[] locate(Path archive, List<Genome> genomes, double[] fitness,
                                           List<Generation> generations, int generation) throws InputFileException {
        Map<Genome, List<Integer>> wanted = new HashMap<>();
        int missing = 0;
        for (int k = 0; k < genomes.size(); k++) {
            if (genomes.get(k) != null) {
                wanted.computeIfAbsent(genomes.get(k), key -> new ArrayList<>()).add(k);
                missing++;
            }
        }
        MapShown.Elite[] found = new MapShown.Elite[genomes.size()];
        for (int g = 0; g < generations.size() && generations.get(g).number() <= generation && missing > 0; g++) {
            Generation candidate = generations.get(g);
            List<Individual> individuals = candidate.individuals();
            for (int i = 0; i < individuals.size() && missing > 0; i++) {
                List<Integer> ks = wanted.get(individuals.get(i).genome());
                if (ks == null) {
                    continue;
                }
                for (int k : ks) {
                    if (found[k] == null && Double.compare(individuals.get(i).fitness(), fitness[k]) == 0) {
                        found[k] = new MapShown.Elite(candidate.number(), i, genomes.get(k), fitness[k]);
                        missing--;
                    }
                }
            }
        }
        if (missing > 0) {
            throw new InputFileException(archive, 1, missing + " of its lives are in no generation up to "
                    + generation + " of the run");
        }
        return found;
    }
}
