package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.Trial;

/**
 * Where a run saved in a {@link RunFolder} continues: its settings, its last complete
 * generation (if any) and, for a run that had not finished generation 0, the population it
 * started from.
 *
 * <p>The folder is written in this order per generation: {@code generation-<g>.txt}, then
 * {@code best-<g>.txt}, then {@code stats.csv} with line g, each atomically. So generation g is
 * <em>complete</em> exactly when {@code stats.csv} holds lines 0..g; anything of a later
 * generation is the remains of one that was cut short. Reading checks that the folder tells one
 * consistent story (the last generation's file reproduces its statistics line), so a
 * hand-edited or damaged folder is refused with {@code file:line: problem} rather than
 * continued into a run that differs from an uninterrupted one. That the last generation is
 * what simulating and breeding give is checked where the run continues, which simulates it
 * again ({@code run.EvolutionRun}); this class reads and writes files only.
 *
 * <p>Every generation's randomness depends on the seed and its number alone, and a generation
 * read back from its file breeds exactly as the one in memory did (genes and fitness are
 * written as Java prints doubles, which reads back to the same bits, and
 * {@link Score#fromRecorded} restores a failed score), so the continued run writes the same
 * bytes as a run that was never interrupted.
 *
 * <p>Its values are immutable, but its folder is the one the resumed run records into: use a
 * point for one resume, from one thread, and read the folder again for the next.
 *
 * @param folder            the folder, ready to record the next generation
 * @param config            the run's settings, from its {@code run.properties}
 * @param lastComplete      the last complete generation; empty if generation 0 was not finished
 * @param startPopulation   the population to evaluate as generation 0 when none is complete:
 *                          {@code initial-population.txt} if the run started from a file;
 *                          empty for a random start (or when a generation is complete)
 * @param version           the program version that began the run, from {@code run.properties}
 *                          (empty if it names none): another version may simulate differently
 * @param statsRebuilt      {@code stats.csv} was missing and its lines were rebuilt from the
 *                          generation files, which hold every fitness; the resume writes it again
 */
public record ResumePoint(RunFolder folder, RunConfig config, Optional<Generation> lastComplete,
                          Optional<List<Genome>> startPopulation, String version, boolean statsRebuilt) {
    public ResumePoint {
        startPopulation = startPopulation.map(List::copyOf);
    }

    /** The number of the next generation to evaluate. */
    public int nextGeneration() {
        return lastComplete.map(g -> g.number() + 1).orElse(0);
    }

    /** Whether every configured generation is already complete. */
    public boolean finished() {
        return nextGeneration() >= config.generations();
    }

    /**
     * Reads the run in {@code directory} without changing it.
     *
     * @throws InputFileException    if it is not a run folder, or a file in it is malformed or
     *                               contradicts another
     * @throws InvalidSettingException if {@code run.properties} holds a value out of range
     */
    public static ResumePoint read(Path directory) throws InputFileException, InvalidSettingException {
        if (!Files.isDirectory(directory)) {
            throw new InputFileException(directory, 0, Files.exists(directory)
                    ? "is not a run folder" : "no such run folder");
        }
        Path settingsFile = directory.resolve(RunFolder.SETTINGS);
        SettingValues settings = readSettings(settingsFile);
        RunConfig config = RunConfig.from(settings);
        String version = settings.version();
        Path statsFile = directory.resolve(RunFolder.STATS);
        if (!Files.exists(statsFile, LinkOption.NOFOLLOW_LINKS)
                && Files.exists(directory.resolve(RunFolder.generationFileName(0)))) {
            return rebuilt(directory, config, version);
        }
        List<StatsFile.Row> statsRows = StatsFile.read(statsFile, config);
        RunFolder folder = reopen(directory, config, statsRows);
        if (statsRows.isEmpty()) {
            return new ResumePoint(folder, config, Optional.empty(), readStartPopulation(directory, config), version,
                    false);
        }
        int last = statsRows.size() - 1;
        Generation generation = readGeneration(folder.generationFile(last), last, config);
        checkStatsRow(statsFile, statsRows, generation);
        return new ResumePoint(folder, config, Optional.of(generation), Optional.empty(), version, false);
    }

    /**
     * A run whose {@code stats.csv} is gone (deleted by hand, say) while its generation files
     * are there: its lines are rebuilt from the files, which hold every fitness, rather than
     * starting again from generation 0 and deleting every generation. Each file is written
     * whole (atomically), so every generation file from 0 on without a gap is complete.
     */
    private static ResumePoint rebuilt(Path directory, RunConfig config, String version) throws InputFileException {
        List<StatsFile.Row> rows = new ArrayList<>();
        Generation last = null;
        for (int g = 0; g < config.generations() && Files.exists(directory.resolve(RunFolder.generationFileName(g)));
                g++) {
            last = readGeneration(directory.resolve(RunFolder.generationFileName(g)), g, config);
            rows.add(StatsFile.Row.of(last));
        }
        return new ResumePoint(reopen(directory, config, rows), config, Optional.of(last), Optional.empty(), version,
                true);
    }

    /**
     * Reads only the settings of the run in {@code directory}, for a reader that needs no more
     * (a chart of its {@code stats.csv}, a report over many runs).
     *
     * @throws InputFileException    if it is not a run folder or its {@code run.properties} is malformed
     * @throws InvalidSettingException if {@code run.properties} holds a value out of range
     */
    public static RunConfig settings(Path directory) throws InputFileException, InvalidSettingException {
        if (!Files.isDirectory(directory)) {
            throw new InputFileException(directory, 0, Files.exists(directory)
                    ? "is not a run folder" : "no such run folder");
        }
        return RunConfig.from(readSettings(directory.resolve(RunFolder.SETTINGS)));
    }

    /**
     * Reads every complete generation of the run, oldest first (the last is
     * {@link #lastComplete}), for a viewer that shows the whole history before it continues.
     * Changes nothing. Each generation file must reproduce its {@code stats.csv} line, as the
     * last one does when the point is read.
     *
     * @throws InputFileException if a generation file is missing, malformed or contradicts
     *                            {@code stats.csv}, or {@code stats.csv} changed since the point was read
     */
    public List<Generation> completeGenerations() throws InputFileException {
        return completeGenerations(0);
    }

    /**
     * Reads the complete generations from {@code first} on, oldest first, as
     * {@link #completeGenerations()} does: for a viewer that follows a run another process
     * writes and has read the earlier ones already.
     *
     * @throws InputFileException as {@link #completeGenerations()} does
     */
    public List<Generation> completeGenerations(int first) throws InputFileException {
        Path statsFile = folder.directory().resolve(RunFolder.STATS);
        List<StatsFile.Row> statsRows = statsRebuilt && !Files.exists(statsFile, LinkOption.NOFOLLOW_LINKS)
                ? folder.statsRows() : StatsFile.read(statsFile, config);
        int complete = nextGeneration();
        if (statsRows.size() != complete) {
            throw new InputFileException(statsFile, 0, "counts " + statsRows.size()
                    + " generations now but " + complete + " when the run was read; read it again");
        }
        List<Generation> generations = new ArrayList<>(Math.max(0, complete - first));
        for (int g = Math.max(0, first); g < complete - 1; g++) {
            Generation generation = readGeneration(folder.generationFile(g), g, config);
            checkStatsRow(statsFile, statsRows, generation);
            generations.add(generation);
        }
        lastComplete.filter(last -> last.number() >= first).ifPresent(generations::add);
        return List.copyOf(generations);
    }

    /**
     * Removes what a cut-short generation left behind, so that the folder holds complete
     * generations only: generation, best and GIF files after the last complete generation, and
     * temporary files of interrupted writes; only regular files named exactly as the run names
     * its own (see {@link RunFolder#generationOf}), never anything else. Rewrites the last complete generation's best file
     * if it is missing. The files removed would be rewritten with the same bytes anyway; they go
     * so that a run stopped again before reaching them leaves no stale file. Call it holding the
     * folder's {@link RunClaim}, as a resumed {@code EvolutionRun} does.
     *
     * @throws IOException if a file cannot be removed or written, or {@code stats.csv} counts
     *                     other generations than when this point was read (another run wrote it)
     */
    public void discardUnfinished() throws IOException {
        Path directory = folder.directory();
        int next = nextGeneration();
        if (statsRebuilt && !Files.exists(directory.resolve(RunFolder.STATS), LinkOption.NOFOLLOW_LINKS)) {
            folder.rewriteStats();
        }
        if (StatsFile.count(directory.resolve(RunFolder.STATS)) != next) {
            // Another run wrote generations since this point was read: removing them would undo its work.
            throw new IOException(directory + ": the run changed since it was read; read it again");
        }
        List<Path> stale = new ArrayList<>();
        try (DirectoryStream<Path> files = Files.newDirectoryStream(directory)) {
            for (Path file : files) {
                String name = file.getFileName().toString();
                int generation = RunFolder.generationOf(name);
                boolean cutShort = generation >= next && generation < config.generations();
                boolean regular = Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS);
                if (regular && (cutShort || RunFolder.isTemporary(name))) {
                    stale.add(file);
                }
            }
        }
        for (Path file : stale) {
            Files.deleteIfExists(file);
        }
        if (lastComplete.isPresent() && !Files.exists(folder.bestFile(next - 1))) {
            PopulationFile.write(folder.bestFile(next - 1), List.of(lastComplete.get().best()),
                    config.blueprint().bodyGenes());
        }
    }

    /**
     * Reads generation {@code number}, complete, from its file and checks it against its line of
     * {@code stats.csv}: for a check that compares it with what the run makes of it.
     *
     * @throws InputFileException if the file is missing, malformed or contradicts {@code stats.csv}
     */
    public Generation readGeneration(int number) throws InputFileException {
        if (number < 0 || number >= nextGeneration()) {
            throw new IllegalArgumentException("generation " + number + " is not complete in " + folder.directory());
        }
        Generation generation = readGeneration(folder.generationFile(number), number, config);
        checkStatsRow(folder.directory().resolve(RunFolder.STATS), folder.statsRows(), generation);
        return generation;
    }

    /**
     * The population the run started from, {@code initial-population.txt}, read now; empty for a
     * run that started from the seed's random population.
     *
     * @throws InputFileException if the file is malformed or holds another population size
     */
    public Optional<List<Genome>> readInitialPopulation() throws InputFileException {
        return readStartPopulation(folder.directory(), config);
    }

    /** Checks that {@code generation}'s line of {@code stats.csv} gives the statistics of its file. */
    private static void checkStatsRow(Path statsFile, List<StatsFile.Row> statsRows, Generation generation)
            throws InputFileException {
        int number = generation.number();
        StatsFile.Row expected = StatsFile.Row.of(generation);
        if (!expected.equals(statsRows.get(number).withoutMap())) {
            throw new InputFileException(statsFile, number + 2, "does not match "
                    + RunFolder.generationFileName(number) + ", which gives '" + expected.line() + "'");
        }
    }

    private static RunFolder reopen(Path directory, RunConfig config, List<StatsFile.Row> rows)
            throws InputFileException {
        try {
            return RunFolder.reopen(directory, config, rows);
        } catch (IOException e) {
            throw new InputFileException(directory, 0, "cannot read the folder: " + e.getMessage(), e);
        }
    }

    private static SettingValues readSettings(Path file) throws InputFileException {
        if (!Files.exists(file)) {
            throw new InputFileException(file.getParent(), 0, "is not a run folder: it has no " + RunFolder.SETTINGS);
        }
        SettingValues values = SettingsFile.readRun(file);
        for (Setting<?> setting : Setting.values()) {
            if (!values.has(setting)) {
                // A default would silently change the run; a run's settings must all be its own.
                throw new InputFileException(file, 0, "lacks '" + setting.key() + "', which a run's settings must hold");
            }
        }
        return values;
    }

    private static Generation readGeneration(Path file, int number, RunConfig config) throws InputFileException {
        List<PopulationFile.Entry> entries = readPopulation(file, config);
        List<Individual> individuals = new ArrayList<>(entries.size());
        for (int i = 0; i < entries.size(); i++) {
            double fitness = entries.get(i).recordedFitness();
            if (!Double.isFinite(fitness)) {
                throw new InputFileException(file, PopulationFile.FIRST_INDIVIDUAL_LINE + i,
                        "records no fitness (NaN); a generation of this run always does");
            }
            double possible = Trial.maxFitnessPx(config.physics(), config.lifespan());
            if (fitness != Score.FAILED_FITNESS && !(Math.abs(fitness) <= possible)) {
                throw new InputFileException(file, PopulationFile.FIRST_INDIVIDUAL_LINE + i, "records fitness "
                        + fitness + ", which no life of " + config.lifespan() + " steps can score (at most "
                        + possible + " px either way, or " + Score.FAILED_FITNESS + " for a broken simulation)");
            }
            individuals.add(new Individual(entries.get(i).genome(), Score.fromRecorded(fitness)));
        }
        return new Generation(number, individuals);
    }

    private static Optional<List<Genome>> readStartPopulation(Path directory, RunConfig config)
            throws InputFileException {
        Path file = directory.resolve(RunFolder.INITIAL_POPULATION);
        if (!Files.exists(file)) {
            return Optional.empty();
        }
        return Optional.of(readPopulation(file, config).stream().map(PopulationFile.Entry::genome).toList());
    }

    private static List<PopulationFile.Entry> readPopulation(Path file, RunConfig config) throws InputFileException {
        List<PopulationFile.Entry> entries = PopulationFile.read(file, config);
        if (entries.size() != config.ga().populationSize()) {
            throw new InputFileException(file, PopulationFile.SIZE_LINE, "holds " + entries.size()
                    + " individuals but the run's population is " + config.ga().populationSize());
        }
        return entries;
    }
}
