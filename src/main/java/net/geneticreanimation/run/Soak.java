package net.geneticreanimation.run;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;

/**
 * The long-run check: one run straight through, sampling the heap after a full collection as
 * it goes, and the same run stopped and resumed in several pieces; the two folders must be
 * identical byte for byte ({@link #differences}) and the heap must not grow with the
 * generations. Timing is left to the caller: nothing here reads the clock. Not thread-safe.
 *
 * @param config     the run to make twice
 * @param pieces     how many pieces the second run is made in (1: not stopped at all)
 * @param sampleEvery sample the heap after every this many generations
 * @param threads    evaluation threads
 */
public record Soak(RunConfig config, int pieces, int sampleEvery, int threads) {
    public Soak {
        if (pieces < 1 || pieces > config.generations()) {
            throw new IllegalArgumentException("pieces must be in 1.." + config.generations() + ", was " + pieces);
        }
        if (sampleEvery < 1) {
            throw new IllegalArgumentException("sampleEvery must be at least 1, was " + sampleEvery);
        }
    }

    /** The used heap, after a full collection, once generation {@code generation} was written. */
    public record HeapSample(int generation, long usedBytes) {
    }

    /** Makes the run straight through into a new folder, sampling the heap as it goes. */
    public List<HeapSample> runWhole(Path directory, String version)
            throws IOException, InterruptedException, InputFileException {
        List<HeapSample> heap = new ArrayList<>();
        new EvolutionRun(RunStart.fresh(config, RunFolder.create(directory, config, version)), threads).evolve(
                new EvolutionRun.Observer() {
                    @Override
                    public void generationDone(Generation generation) {
                        if ((generation.number() + 1) % sampleEvery == 0) {
                            heap.add(new HeapSample(generation.number(), usedHeapAfterCollection()));
                        }
                    }
                });
        return heap;
    }

    /**
     * Makes the run into a new folder in {@link #pieces} pieces: stopped (by interrupt, as
     * Ctrl-C stops it) after each generation of {@link #stops}, then resumed from the folder.
     *
     * @return the last complete generation when each piece ended, read from the folder: the
     *         stops, then the last generation, if every piece stopped where it was meant to
     */
    public List<Integer> runInPieces(Path directory, String version)
            throws IOException, InputFileException, InvalidSettingException {
        List<Integer> stops = stops();
        List<Integer> ends = new ArrayList<>();
        EvolutionRun first = new EvolutionRun(RunStart.fresh(config, RunFolder.create(directory, config, version)),
                threads);
        int firstStop = stops.isEmpty() ? -1 : stops.get(0);
        piece(() -> first.evolve(stopAfter(firstStop)));
        ends.add(StatsFile.count(directory.resolve(RunFolder.STATS)) - 1);
        for (int piece = 1; piece < pieces; piece++) {
            EvolutionRun run = new EvolutionRun(RunStart.saved(ResumePoint.read(directory)), threads);
            int stop = piece < stops.size() ? stops.get(piece) : -1;
            piece(() -> run.evolve(stopAfter(stop)));
            ends.add(StatsFile.count(directory.resolve(RunFolder.STATS)) - 1);
        }
        return List.copyOf(ends);
    }

    /** One piece of a run, which ends when the run is done or stopped by interrupt. */
    private interface Piece {
        Generation run() throws IOException, InterruptedException, InputFileException;
    }

    private static void piece(Piece piece) throws IOException, InputFileException {
        try {
            piece.run();
        } catch (InterruptedException stopped) {
            // The stop this piece was meant to end with.
        } finally {
            Thread.interrupted();
        }
    }

    /**
     * The generations after which the second run stops: spread evenly, every other one moved
     * by one so that the pieces differ in size, each after the one before (no piece is empty,
     * however many pieces the generations allow) and never at the last generation.
     */
    public List<Integer> stops() {
        List<Integer> stops = new ArrayList<>();
        int previous = -1;
        for (int piece = 1; piece < pieces; piece++) {
            int spread = (int) ((long) config.generations() * piece / pieces) - 1 + piece % 2;
            // Room for the stops still to come, each at least one generation after this one.
            int latest = config.generations() - 2 - (pieces - 1 - piece);
            int stop = Math.max(previous + 1, Math.min(spread, latest));
            stops.add(stop);
            previous = stop;
        }
        return stops;
    }

    private static EvolutionRun.Observer stopAfter(int number) {
        return new EvolutionRun.Observer() {
            @Override
            public void generationDone(Generation generation) {
                if (generation.number() == number) {
                    Thread.currentThread().interrupt();
                }
            }
        };
    }

    private static long usedHeapAfterCollection() {
        System.gc();
        return ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
    }

    /** The names of the files in {@code folder}, hidden ones included, sorted. */
    public static List<String> names(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    /** The names of the files that differ between two folders, or are in one only; empty if identical. */
    public static List<String> differences(Path a, Path b) throws IOException {
        List<String> differences = new ArrayList<>();
        List<String> namesOfA = names(a);
        List<String> namesOfB = names(b);
        for (String name : namesOfA) {
            if (!namesOfB.contains(name)
                    || !Arrays.equals(Files.readAllBytes(a.resolve(name)), Files.readAllBytes(b.resolve(name)))) {
                differences.add(name);
            }
        }
        namesOfB.stream().filter(name -> !namesOfA.contains(name)).forEach(differences::add);
        return differences;
    }
}
