package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.evolution.FitnessStats;
import net.geneticreanimation.evolution.Generation;

/**
 * A run's folder, written the same way by the command line and the GUI:
 * <ul>
 * <li>{@code run.properties}: every setting that affects results, the seed and the version;</li>
 * <li>{@code generation-<g>.txt}: generation g in the original's population format;</li>
 * <li>{@code best-<g>.txt}: generation g's fittest, a population file of one, replayable alone;</li>
 * <li>{@code best-<g>.gif}: generation g's fittest replayed as an animated GIF, when the run records;</li>
 * <li>{@code stats.csv}: generation, min, mean, max, failed (no timings, so that two runs
 *     with the same seed give identical bytes);</li>
 * <li>{@code initial-population.txt}: the starting population, when it came from a file.</li>
 * </ul>
 * Every file is written atomically, so a crash leaves each one complete or absent. Not
 * thread-safe: one thread records generations.
 */
public final class RunFolder {
    public static final String SETTINGS = "run.properties";
    public static final String STATS = "stats.csv";
    public static final String INITIAL_POPULATION = "initial-population.txt";
    public static final String STATS_HEADER = "generation,min,mean,max,failed";

    private final Path directory;
    private final List<String> statsLines = new ArrayList<>();

    private RunFolder(Path directory) {
        this.directory = directory;
    }

    /**
     * Creates (or takes an empty) folder for a new run and writes its settings.
     *
     * @throws IOException if the folder cannot be made or written, or already holds a run
     */
    public static RunFolder create(Path directory, RunConfig config, String version) throws IOException {
        if (Files.exists(directory) && !Files.isDirectory(directory)) {
            throw new IOException(directory + ": exists and is not a folder");
        }
        Files.createDirectories(directory);
        if (Files.exists(directory.resolve(SETTINGS))) {
            throw new IOException(directory + ": already holds a run (" + SETTINGS + " exists); choose another --out");
        }
        RunFolder folder = new RunFolder(directory);
        AtomicFiles.write(directory.resolve(SETTINGS), SettingsFile.format(config, version));
        return folder;
    }

    /**
     * A new folder under {@code runs/}: run-&lt;date-time&gt;-seed&lt;seed&gt;, with a suffix if taken. The
     * clock names the folder only; it never touches results.
     */
    public static Path newDefaultPath(long seed) {
        String stamp = LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss"));
        Path base = Path.of("runs", "run-" + stamp + "-seed" + seed);
        Path candidate = base;
        for (int i = 2; Files.exists(candidate); i++) {
            candidate = Path.of(base + "-" + i);
        }
        return candidate;
    }

    public static String generationFileName(int number) {
        return "generation-" + number + ".txt";
    }

    public static String bestFileName(int number) {
        return "best-" + number + ".txt";
    }

    /** The animated GIF of generation g's best, written when a run records ({@code evolve --record}). */
    public static String bestGifFileName(int number) {
        return "best-" + number + ".gif";
    }

    public Path directory() {
        return directory;
    }

    public Path generationFile(int number) {
        return directory.resolve(generationFileName(number));
    }

    public Path bestFile(int number) {
        return directory.resolve(bestFileName(number));
    }

    public Path bestGifFile(int number) {
        return directory.resolve(bestGifFileName(number));
    }

    /** Keeps a copy of a starting population read from a file. */
    public void recordInitialPopulation(String populationText) throws IOException {
        AtomicFiles.write(directory.resolve(INITIAL_POPULATION), populationText);
    }

    /** Writes one finished generation: its population, its best, and the statistics so far. */
    public void record(Generation generation) throws IOException {
        PopulationFile.write(generationFile(generation.number()), generation.individuals());
        PopulationFile.write(bestFile(generation.number()), List.of(generation.best()));
        statsLines.add(statsLine(generation.number(), generation.stats()));
        StringBuilder stats = new StringBuilder(STATS_HEADER).append('\n');
        statsLines.forEach(line -> stats.append(line).append('\n'));
        AtomicFiles.write(directory.resolve(STATS), stats.toString());
    }

    static String statsLine(int number, FitnessStats stats) {
        return number + "," + stats.min() + "," + stats.mean() + "," + stats.max() + "," + stats.failed();
    }
}
