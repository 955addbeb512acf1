package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.evolution.Generation;

/**
 * A run's folder, written the same way by the command line and the GUI:
 * <ul>
 * <li>{@code run.properties}: every setting that affects results, the seed and the version;</li>
 * <li>{@code generation-<g>.txt}: generation g in the original's population format;</li>
 * <li>{@code best-<g>.txt}: generation g's fittest, a population file of one, replayable alone;</li>
 * <li>{@code best-<g>.gif}: generation g's fittest replayed as an animated GIF, when the run records;</li>
 * <li>{@code stats.csv}: generation, min, mean, max, failed (see {@link StatsFile});</li>
 * <li>{@code initial-population.txt}: the starting population, when it came from a file.</li>
 * </ul>
 * Every file is written atomically, so a crash leaves each one complete or absent; generation g
 * is complete once {@code stats.csv} holds its line, which is written last (see
 * {@link ResumePoint}). Not thread-safe: one thread records generations.
 */
public final class RunFolder {
    public static final String SETTINGS = "run.properties";
    public static final String STATS = "stats.csv";
    public static final String INITIAL_POPULATION = "initial-population.txt";

    private final Path directory;
    private final List<StatsFile.Row> statsRows = new ArrayList<>();

    private RunFolder(Path directory) {
        this.directory = directory;
    }

    /**
     * Creates (or takes an empty) folder for a new run and writes its settings.
     *
     * @throws IOException if the folder cannot be made or written, or already holds a run
     */
    public static RunFolder create(Path directory, RunConfig config, String version) throws IOException {
        return create(directory, config, version, null);
    }

    /**
     * Creates a folder for a new run that starts from a population read from a file, keeping a
     * copy of that file's text ({@code null}: a random start). The copy is written before
     * {@code run.properties}, which marks the folder as a run, so a crash between the two can
     * never leave a run that resumes from a random population instead.
     *
     * @throws IOException if the folder cannot be made or written, or already holds a run
     */
    public static RunFolder create(Path directory, RunConfig config, String version, String initialPopulationText)
            throws IOException {
        if (Files.exists(directory) && !Files.isDirectory(directory)) {
            throw new IOException(directory + ": exists and is not a folder");
        }
        try {
            Files.createDirectories(directory);
        } catch (IOException e) {
            throw new IOException(directory + ": cannot create the folder: " + AtomicFiles.reason(e), e);
        }
        if (Files.exists(directory.resolve(SETTINGS))) {
            throw new IOException(directory + ": already holds a run (" + SETTINGS + " exists); choose another --out,"
                    + " or continue that run with --resume");
        }
        RunFolder folder = new RunFolder(directory);
        if (initialPopulationText != null) {
            AtomicFiles.write(directory.resolve(INITIAL_POPULATION), initialPopulationText);
        }
        AtomicFiles.write(directory.resolve(SETTINGS), SettingsFile.format(config, version));
        AtomicFiles.forceFolder(directory);
        return folder;
    }

    /** A folder that already holds the first {@code statsRows.size()} generations, to continue it. */
    static RunFolder reopen(Path directory, List<StatsFile.Row> statsRows) {
        RunFolder folder = new RunFolder(directory);
        folder.statsRows.addAll(statsRows);
        return folder;
    }

    /**
     * A new folder under {@code runs/}: run-&lt;date-time&gt;-seed&lt;seed&gt;, with a suffix if taken. The
     * caller reads the clock, which names the folder only and never touches results.
     */
    public static Path newDefaultPath(long seed, LocalDateTime startedAt) {
        String stamp = startedAt.format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss"));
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

    /** Writes one finished generation: its population, its best, and the statistics so far. */
    public void record(Generation generation) throws IOException {
        PopulationFile.write(generationFile(generation.number()), generation.individuals());
        PopulationFile.write(bestFile(generation.number()), List.of(generation.best()));
        List<StatsFile.Row> rows = new ArrayList<>(statsRows);
        rows.add(StatsFile.Row.of(generation));
        StatsFile.write(directory.resolve(STATS), rows);
        AtomicFiles.forceFolder(directory);
        // Only now: a failed write must not leave a line in memory that the file lacks.
        statsRows.add(rows.get(rows.size() - 1));
    }
}
