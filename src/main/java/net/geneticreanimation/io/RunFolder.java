package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import net.geneticreanimation.evolution.Generation;

/**
 * A run's folder, written the same way by the command line and the GUI:
 * <ul>
 * <li>{@code run.properties}: every setting that affects results, the seed and the version;</li>
 * <li>{@code generation-<g>.txt}: generation g in the original's population format;</li>
 * <li>{@code best-<g>.txt}: generation g's fittest, a population file of one, replayable alone;</li>
 * <li>{@code best-<g>.gif}: generation g's fittest replayed as an animated GIF, when the run records;</li>
 * <li>{@code search-<g>.txt}: with algorithm=cma-es, the state generation g was drawn from ({@code CmaState});</li>
 * <li>{@code archive-<g>.txt}: with algorithm=novelty or map-elites, the archive after generation g
 * ({@code NoveltyArchive}, {@code EliteMap}), written before {@code stats.csv} marks g complete;</li>
 * <li>{@code stats.csv}: generation, min, mean, max, failed (see {@link StatsFile});</li>
 * <li>{@code initial-population.txt}: the starting population, when it came from a file, byte for byte;</li>
 * <li>{@code run.lock}: empty; locked while a process writes the folder ({@link RunClaim}).</li>
 * </ul>
 * Every file is written atomically, so a crash leaves each one complete or absent; generation g
 * is complete once {@code stats.csv} holds its line, which is written last (see
 * {@link ResumePoint}). Not thread-safe: one thread records generations.
 */
public final class RunFolder {
    public static final String SETTINGS = "run.properties";
    public static final String STATS = "stats.csv";
    public static final String INITIAL_POPULATION = "initial-population.txt";
    /** Empty; its operating-system lock marks the folder as being written (see {@link RunClaim}). */
    public static final String LOCK = "run.lock";
    /** The per-generation files, named exactly as the run names them (no leading zeros). */
    private static final Pattern GENERATION_FILE = Pattern.compile(
            "(?:generation-(0|[1-9]\\d{0,8})\\.txt|best-(0|[1-9]\\d{0,8})\\.(?:txt|gif)|search-(0|[1-9]\\d{0,8})\\.txt|archive-(0|[1-9]\\d{0,8})\\.txt)");
    /** Temporary files of {@link AtomicFiles} for the files of a run, and only those. */
    private static final Pattern TEMPORARY = Pattern.compile("\\.(?:" + GENERATION_FILE.pattern() + "|"
            + Pattern.quote(STATS) + "|" + Pattern.quote(SETTINGS) + "|" + Pattern.quote(INITIAL_POPULATION)
            + ")(?:\\.\\d+-\\d+)?" + Pattern.quote(AtomicFiles.TEMPORARY_SUFFIX));

    private final Path directory;
    /** Which folder the run writes ({@link #identity}): a path that comes to lead elsewhere is refused. */
    private final Object identity;
    /** Held from {@link #create} until {@link #claim} hands it on; null otherwise. */
    private RunClaim claim;
    private final List<StatsFile.Row> statsRows = new ArrayList<>();
    /** The body genes at the end of every genome of the run: its population files say so in their header. */
    private final int bodyGenes;

    private RunFolder(Path directory, Object identity, int bodyGenes) {
        this.directory = directory;
        this.identity = identity;
        this.bodyGenes = bodyGenes;
    }

    /**
     * Creates (or takes an empty) folder for a new run and writes its settings.
     *
     * @throws IOException if the folder cannot be made or written, or already holds a run
     */
    public static RunFolder create(Path directory, RunConfig config, String version) throws IOException {
        return create(directory, config, version, (byte[]) null);
    }

    /** As {@link #create(Path, RunConfig, String, byte[])}, the starting population given as text (UTF-8). */
    public static RunFolder create(Path directory, RunConfig config, String version, String initialPopulationText)
            throws IOException {
        return create(directory, config, version,
                initialPopulationText == null ? null : initialPopulationText.getBytes(StandardCharsets.UTF_8));
    }

    /**
     * Creates a folder for a new run that starts from a population file, keeping a copy of the
     * file's bytes exactly as they were read ({@code null}: a random start), so that the copy
     * reads as the file did, whatever its encoding or byte order mark. The copy is written
     * before {@code run.properties}, which marks the folder as a run, so a crash between the two
     * can never leave a run that resumes from a random population instead.
     *
     * @throws IOException if the folder cannot be made or written, already holds a run or other
     *                     files, or another process is creating or writing it
     */
    public static RunFolder create(Path directory, RunConfig config, String version, byte[] initialPopulation)
            throws IOException {
        // Checked before anything is made, so that a refused folder is left exactly as it was
        // (not even a lock file added to it).
        checkNew(directory);
        createFolders(directory);
        RunFolder folder = new RunFolder(directory, identity(directory), config.blueprint().bodyGenes());
        // Claimed before anything is written, so that of two runs started on one folder at once,
        // one writes it and the other is refused; the claim is handed to the run that writes the
        // folder (see #claim), so that no other process can slip in between.
        RunClaim claim = RunClaim.take(directory);
        try {
            // Checked again now that the folder is claimed: it may have been filled, or its path
            // replaced by a link to another folder, since the first check.
            folder.checkUnchanged();
            checkNew(directory);
            removeTemporaries(directory);
            if (initialPopulation != null) {
                folder.checkUnchanged();
                AtomicFiles.write(directory.resolve(INITIAL_POPULATION), initialPopulation);
            }
            folder.checkUnchanged();
            AtomicFiles.write(directory.resolve(SETTINGS), SettingsFile.format(config, version));
            AtomicFiles.forceFolder(directory);
            folder.claim = claim;
            return folder;
        } catch (IOException | RuntimeException e) {
            claim.close();
            throw e;
        }
    }

    /**
     * Creates {@code directory} and the folders above it that are missing; if that fails (a name
     * too long, a path too deep), removes again the folders it made, so a refused {@code --out}
     * leaves nothing behind.
     */
    static void createFolders(Path directory) throws OutputFiles.Refused {
        List<Path> made = new ArrayList<>();
        for (Path folder = directory.toAbsolutePath(); folder != null && !Files.exists(folder, LinkOption.NOFOLLOW_LINKS);
             folder = folder.getParent()) {
            made.add(folder);
        }
        try {
            Files.createDirectories(directory);
        } catch (IOException e) {
            for (Path folder : made) {
                try {
                    Files.deleteIfExists(folder);
                } catch (IOException stillThere) {
                    // Not empty, or not ours to remove: left as it is.
                }
            }
            throw new OutputFiles.Refused(directory + ": cannot create the folder: " + AtomicFiles.reason(e));
        }
    }

    /**
     * Refuses, changing nothing, a folder a new run must not write: an empty path, a link that
     * leads nowhere, a file, a folder that holds a run, the start of a run (a starting population
     * without {@code run.properties}: a run from a file stopped before it began, whose population
     * a new run would otherwise take as its own), or any file a run does not leave while it is
     * being created. A lone {@code run.lock} and temporary files of a run's files are all a new
     * run may find (the temporary files are removed).
     *
     * @throws OutputFiles.Refused saying why
     */
    public static void checkNew(Path directory) throws OutputFiles.Refused {
        Optional<NotNew> notNew = whyNotNew(directory);
        if (notNew.isEmpty()) {
            return;
        }
        throw new OutputFiles.Refused(switch (notNew.get().reason()) {
            case EMPTY_PATH -> "the run folder's path is empty; name a folder";
            case DANGLING_LINK -> directory + ": is a symbolic link that leads nowhere (its target is missing, or"
                    + " links form a loop)";
            case NOT_A_FOLDER -> directory + ": exists and is not a folder";
            case HOLDS_A_RUN -> directory + ": already holds a run (" + SETTINGS + " exists); choose another --out,"
                    + " or continue that run with --resume";
            case STALE_START -> directory + ": holds " + INITIAL_POPULATION + " but no " + SETTINGS + ": a run from a"
                    + " population file was stopped before it began; a new run here would start from that population,"
                    + " so remove the folder (or that file) first, or choose another";
            case HOLDS_OTHER_FILES -> directory + ": is not empty and holds no run (" + SETTINGS + " is missing, "
                    + notNew.get().detail() + " is there); choose a new or empty folder";
            case UNREADABLE -> directory + ": cannot read the folder: " + notNew.get().detail();
        });
    }

    /** Removes the temporary files an interrupted creation of a run left (the new run writes its own). */
    private static void removeTemporaries(Path directory) throws IOException {
        List<Path> stale = new ArrayList<>();
        try (DirectoryStream<Path> files = Files.newDirectoryStream(directory)) {
            for (Path file : files) {
                if (isTemporary(file.getFileName().toString()) && Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS)) {
                    stale.add(file);
                }
            }
        }
        for (Path file : stale) {
            Files.deleteIfExists(file);
        }
    }

    /** Which folder {@code directory} leads to (following links, as every write does): its file key, or null where there is none. */
    private static Object identity(Path directory) throws IOException {
        return Files.readAttributes(directory, BasicFileAttributes.class).fileKey();
    }

    /**
     * Refuses to write on if the folder's path no longer leads to the folder the run began with
     * (it was removed, or replaced by a link to another folder): checked after the claim is
     * taken and before each file of the run's start and each generation's files, so that a
     * swapped path does not have a run's files written among someone else's.
     *
     * @throws IOException naming the folder
     */
    public void checkUnchanged() throws IOException {
        Object now;
        try {
            now = identity(directory);
        } catch (IOException e) {
            now = null;
        }
        if (identity != null && !identity.equals(now)) {
            throw new IOException(directory + ": is no longer the folder this run began writing (it was removed,"
                    + " or replaced by a link or another folder); nothing more is written there");
        }
    }

    /**
     * The claim to write this folder: for a folder just created, the claim taken to create it,
     * handed over once (the folder stays claimed from its creation until the run that writes it
     * ends); otherwise a new one. The caller closes it.
     *
     * @throws RunClaim.Busy if another process is writing the folder
     */
    public RunClaim claim() throws IOException {
        RunClaim held = claim;
        claim = null;
        return held != null ? held : RunClaim.take(directory);
    }

    /**
     * Why a folder cannot take a new run, as a reason each user interface words its own way
     * (the command line names its options, the window its menus). Immutable.
     *
     * @param detail the file that is in the way, or why the folder cannot be read; else empty
     */
    public record NotNew(Reason reason, String detail) {
        public enum Reason {
            /** The path is empty. */
            EMPTY_PATH,
            /** A symbolic link whose target is missing, or links that form a loop. */
            DANGLING_LINK,
            /** A file, not a folder. */
            NOT_A_FOLDER,
            /** It holds a run: {@code run.properties} is there. */
            HOLDS_A_RUN,
            /**
             * The start of a run: a starting population without {@code run.properties}, left by a
             * run from a population file stopped before it began, whose population a new run
             * would otherwise take as its own.
             */
            STALE_START,
            /** It holds files no run's creation leaves, so a run would write among them. */
            HOLDS_OTHER_FILES,
            UNREADABLE
        }
    }

    /**
     * Why a new run must not be created in {@code directory}, or empty if it may: the folder
     * is missing, empty, or holds only a lone {@code run.lock} and temporary files of a run's
     * files (which the new run removes). The one rule for the command line and the window alike.
     */
    public static Optional<NotNew> whyNotNew(Path directory) {
        if (directory.toString().isEmpty()) {
            return Optional.of(new NotNew(NotNew.Reason.EMPTY_PATH, ""));
        }
        if (Files.isSymbolicLink(directory) && !Files.exists(directory)) {
            return Optional.of(new NotNew(NotNew.Reason.DANGLING_LINK, ""));
        }
        if (!Files.exists(directory)) {
            return Optional.empty();
        }
        if (!Files.isDirectory(directory)) {
            return Optional.of(new NotNew(NotNew.Reason.NOT_A_FOLDER, ""));
        }
        // One listing decides, so that a run another process creates meanwhile reads as a run
        // (its run.properties) and never as a stranger's file.
        try (DirectoryStream<Path> files = Files.newDirectoryStream(directory)) {
            List<String> names = new ArrayList<>();
            for (Path file : files) {
                names.add(file.getFileName().toString());
            }
            if (names.contains(SETTINGS)) {
                return Optional.of(new NotNew(NotNew.Reason.HOLDS_A_RUN, ""));
            }
            if (names.contains(INITIAL_POPULATION)) {
                return Optional.of(new NotNew(NotNew.Reason.STALE_START, INITIAL_POPULATION));
            }
            // The first by name, so the message is the same whatever order the folder lists in.
            Optional<String> other = names.stream().filter(name -> !name.equals(LOCK) && !isTemporary(name)).sorted()
                    .findFirst();
            return other.map(name -> new NotNew(NotNew.Reason.HOLDS_OTHER_FILES, name));
        } catch (IOException e) {
            return Optional.of(new NotNew(NotNew.Reason.UNREADABLE, AtomicFiles.reason(e)));
        }
    }

    /** The statistics of the generations recorded so far, as {@code stats.csv} holds them. */
    List<StatsFile.Row> statsRows() {
        return List.copyOf(statsRows);
    }

    /** Writes {@code stats.csv} for the generations recorded so far: to restore a lost one. */
    void rewriteStats() throws IOException {
        StatsFile.write(directory.resolve(STATS), statsRows);
        AtomicFiles.forceFolder(directory);
    }

    /** A folder that already holds the first {@code statsRows.size()} generations, to continue it. */
    static RunFolder reopen(Path directory, RunConfig config, List<StatsFile.Row> statsRows) throws IOException {
        RunFolder folder = new RunFolder(directory, identity(directory), config.blueprint().bodyGenes());
        folder.statsRows.addAll(statsRows);
        return folder;
    }

    /**
     * A new folder under the installation's runs folder ({@code runs/} here when started from
     * the jar, the user's when installed: see {@link Installation}):
     * run-&lt;date-time&gt;-seed&lt;seed&gt;, with a suffix if taken. The caller reads the clock,
     * which names the folder only and never touches results.
     */
    public static Path newDefaultPath(long seed, LocalDateTime startedAt) {
        String stamp = startedAt.format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss"));
        Path base = Installation.current().runs().resolve("run-" + stamp + "-seed" + seed);
        Path candidate = base;
        for (int i = 2; Files.exists(candidate); i++) {
            candidate = Path.of(base + "-" + i);
        }
        return candidate;
    }

    /**
     * The generation whose file {@code name} is ({@code generation-<g>.txt}, {@code best-<g>.txt}
     * or {@code best-<g>.gif}, exactly as the run names them), or -1 if it is none of those.
     */
    public static int generationOf(String name) {
        Matcher matcher = GENERATION_FILE.matcher(name);
        if (!matcher.matches()) {
            return -1;
        }
        return Integer.parseInt(matcher.group(1) != null ? matcher.group(1)
                : matcher.group(2) != null ? matcher.group(2) : matcher.group(3) != null ? matcher.group(3)
                : matcher.group(4));
    }

    /** Whether {@code name} is a temporary file of an interrupted write of one of the run's files. */
    public static boolean isTemporary(String name) {
        return TEMPORARY.matcher(name).matches();
    }

    /** Whether {@code name} is the name of one of the files a run writes into its folder. */
    public static boolean isRunFile(String name) {
        return name.equals(SETTINGS) || name.equals(STATS) || name.equals(INITIAL_POPULATION) || name.equals(LOCK)
                || generationOf(name) >= 0 || isTemporary(name);
    }

    public static String generationFileName(int number) {
        return "generation-" + number + ".txt";
    }

    public static String bestFileName(int number) {
        return "best-" + number + ".txt";
    }

    /** The state a search other than the GA drew generation g from (algorithm=cma-es), written before it is evaluated. */
    public static String searchStateFileName(int number) {
        return "search-" + number + ".txt";
    }

    public Path searchStateFile(int number) {
        return directory.resolve(searchStateFileName(number));
    }

    /** The archive after generation g of a search by behaviour (algorithm=novelty, map-elites). */
    public static String archiveFileName(int number) {
        return "archive-" + number + ".txt";
    }

    public Path archiveFile(int number) {
        return directory.resolve(archiveFileName(number));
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
        record(generation, StatsFile.Row.of(generation));
    }

    /** As {@link #record(Generation)}, its {@code stats.csv} line {@code row} (a MAP-Elites run's, with the map's figures). */
    public void record(Generation generation, StatsFile.Row row) throws IOException {
        if (!row.withoutMap().equals(StatsFile.Row.of(generation))) {
            throw new IllegalArgumentException("the line " + row.line() + " is not generation " + generation.number()
                    + "'s");
        }
        checkUnchanged();
        PopulationFile.write(generationFile(generation.number()), generation.individuals(), bodyGenes);
        PopulationFile.write(bestFile(generation.number()), List.of(generation.best()), bodyGenes);
        List<StatsFile.Row> rows = new ArrayList<>(statsRows);
        rows.add(row);
        StatsFile.write(directory.resolve(STATS), rows);
        AtomicFiles.forceFolder(directory);
        // Only now: a failed write must not leave a line in memory that the file lacks.
        statsRows.add(rows.get(rows.size() - 1));
    }
}
