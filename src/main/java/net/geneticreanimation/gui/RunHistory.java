package net.geneticreanimation.gui;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.regex.Pattern;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.SettingsFile;

/**
 * A run folder as the window shows it: its settings, every complete generation, whether the
 * run is complete or cut short, and whether another process is writing it now. Read
 * completely and checked without changing anything (not even a lock is left behind), so a
 * bad folder changes nothing. Reading a long run takes a while (about 2 s for 1000
 * generations of 100 worms), so the window reads off the Event Dispatch Thread. Its values
 * are immutable; like its {@link ResumePoint}, it serves one continuation, handed from the
 * thread that read it to the one that continues it.
 *
 * @param point        where the run would continue
 * @param generations  every complete generation in the folder, oldest first
 * @param beingWritten whether another process is writing the run at the moment it was read
 * @param foreignFiles names in the folder that no run writes, sorted: a folder with any is
 *                     shown but never continued, since the run would write among someone's files
 */
public record RunHistory(ResumePoint point, List<Generation> generations, boolean beingWritten,
                         List<String> foreignFiles) {
    /** Every name a run writes into its folder (and the temporary files of their atomic writes). */
    private static final Pattern RUN_FILE = Pattern.compile("\\.?(?:(?:generation|best)-(?:0|[1-9]\\d{0,8})\\.txt|"
            + "best-(?:0|[1-9]\\d{0,8})\\.gif|" + Pattern.quote(RunFolder.STATS) + "|" + Pattern.quote(RunFolder.SETTINGS)
            + "|" + Pattern.quote(RunFolder.INITIAL_POPULATION) + "|\\.lock|run\\.lock)(?:\\.tmp|\\.\\w+\\.tmp)?");

    public RunHistory {
        Objects.requireNonNull(point, "point");
        generations = List.copyOf(generations);
        foreignFiles = List.copyOf(foreignFiles);
    }

    /**
     * Reads the run in {@code directory} without changing it.
     *
     * @throws InputFileException      if it is not a run folder (among others, when its
     *                                 {@code run.properties} was not written by this program),
     *                                 or a file in it is malformed or contradicts another
     * @throws InvalidSettingException if its {@code run.properties} holds a value out of range
     */
    public static RunHistory read(Path directory) throws InputFileException, InvalidSettingException {
        return readAfter(directory, List.of());
    }

    /**
     * Reads the run in {@code directory} again, knowing its first generations already: only the
     * generation files after {@code known} are read, so following a long run costs little.
     */
    static RunHistory readAfter(Path directory, List<Generation> known) throws InputFileException,
            InvalidSettingException {
        checkWrittenByThisProgram(directory);
        InputFileException changing = null;
        // A run another process writes may gain a generation between two reads: read it again.
        for (int attempt = 0; attempt < 3; attempt++) {
            ResumePoint point = ResumePoint.read(directory);
            try {
                List<Generation> generations = new ArrayList<>(known.subList(0,
                        Math.min(known.size(), point.nextGeneration())));
                generations.addAll(point.completeGenerations(generations.size()));
                return new RunHistory(point, generations, beingWritten(point.folder()), foreignFiles(directory));
            } catch (InputFileException e) {
                if (!e.getMessage().contains("read it again")) {
                    throw e;
                }
                changing = e;
            }
        }
        throw changing;
    }

    /**
     * Refuses a folder whose {@code run.properties} this program did not write as a run's
     * settings: every run folder's starts with {@link SettingsFile#RUN_HEADER}.
     */
    static void checkWrittenByThisProgram(Path directory) throws InputFileException {
        Path settings = directory.resolve(RunFolder.SETTINGS);
        if (!Files.isRegularFile(settings)) {
            return; // ResumePoint names what is missing
        }
        String first;
        try (BufferedReader in = Files.newBufferedReader(settings, StandardCharsets.ISO_8859_1)) {
            char[] start = new char[SettingsFile.RUN_HEADER.length() + 2];
            int read = in.read(start);
            first = read <= 0 ? "" : new String(start, 0, read).lines().findFirst().orElse("");
        } catch (IOException e) {
            throw new InputFileException(settings, 0, "cannot read: " + e.getMessage(), e);
        }
        if (!first.replace("\uFEFF", "").equals(SettingsFile.RUN_HEADER)) {
            throw new InputFileException(settings, 1, "was not written by this program for a run (a run's"
                    + " settings start with '" + SettingsFile.RUN_HEADER + "'), so " + directory
                    + " is not a run folder of this program");
        }
    }

    private static boolean beingWritten(RunFolder folder) {
        // Asked without claiming: a claim would create the lock file of a folder that has none.
        return RunClaim.held(folder.directory());
    }

    private static List<String> foreignFiles(Path directory) throws InputFileException {
        List<String> foreign = new ArrayList<>();
        try (DirectoryStream<Path> files = Files.newDirectoryStream(directory)) {
            for (Path file : files) {
                String name = file.getFileName().toString();
                if (!RUN_FILE.matcher(name).matches()) {
                    foreign.add(name);
                }
            }
        } catch (IOException e) {
            throw new InputFileException(directory, 0, "cannot list the folder: " + e.getMessage(), e);
        }
        foreign.sort(null);
        return foreign;
    }

    public Path directory() {
        return point.folder().directory();
    }

    public RunConfig config() {
        return point.config();
    }

    /** Whether every configured generation is complete: nothing to continue. */
    public boolean complete() {
        return point.finished();
    }

    /** Whether the window may offer to continue the run: cut short, nobody writes it, only run files in it. */
    public boolean continuable() {
        return !complete() && !beingWritten && foreignFiles.isEmpty();
    }

    /** Why the run cannot be continued, or null if it can. */
    public String whyNotContinuable() {
        if (complete()) {
            return completeText();
        }
        if (beingWritten) {
            return directory() + ": another process is writing this run; let it finish or stop it first";
        }
        if (!foreignFiles.isEmpty()) {
            return directory() + " holds files no run writes (" + String.join(", ", foreignFiles.subList(0,
                    Math.min(3, foreignFiles.size()))) + (foreignFiles.size() > 3 ? ", ..." : "")
                    + "), so it is not continued here";
        }
        return null;
    }

    /** E.g. "complete, 30 generations" or "cut short: 12 of 30 generations complete". */
    public String describe() {
        int total = config().generations();
        return complete() ? "complete, " + total + " generations"
                : (beingWritten ? "being written: " : "cut short: ") + generations.size() + " of " + total
                        + " generations complete";
    }

    /** The line that says a complete run has nothing to continue. */
    public String completeText() {
        return "the run in " + directory() + " is already complete (" + config().generations()
                + " generations); there is nothing to continue";
    }

    /** What continuing writes, for the question the window asks first. */
    public String continueQuestion() {
        int next = point.nextGeneration();
        int last = config().generations() - 1;
        return "Continue the run in\n" + directory() + "\nfrom generation " + next + "?\n\n"
                + "It writes generation-" + next + ".txt to generation-" + last + ".txt, best-" + next + ".txt to best-"
                + last + ".txt and stats.csv there,\nand removes what the cut-short generation " + next + " left.";
    }
}
