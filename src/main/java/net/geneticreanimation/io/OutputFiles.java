package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.Collection;

/**
 * The one rule for a file a command writes because the user named it ({@code replay --csv},
 * {@code --trace}, {@code --gif}, {@code plot --out}, {@code gui --screenshot}, the window's
 * exports): it must be a regular file or nothing yet, in a folder that exists and can be
 * written; never a file the command reads (its {@link ReadFiles}: genomes, settings, body and
 * experiment files and every file they name); and never a file of a run folder (a folder holding
 * {@value RunFolder#SETTINGS} or {@value RunFolder#LOCK}), which only the run itself writes,
 * so that no chart, trace or table can replace a run's settings, statistics, genomes or lock.
 * A run writing its own folder goes through {@link RunFolder}, never through this rule.
 * Stateless and thread-safe.
 */
public final class OutputFiles {
    private OutputFiles() {
    }

    /** An output refused before anything was written: bad input, exit 2; nothing was changed. */
    public static final class Refused extends IOException {
        public Refused(String message) {
            super(message);
        }
    }

    /**
     * Refuses {@code target} as an output of a command that reads {@code inputs} (files or
     * folders), by the rule above. {@code option} names it in the message (e.g. "--trace").
     *
     * @throws Refused naming the option, the file and why; nothing is changed
     */
    public static void check(String option, Path target, Collection<Path> inputs) throws Refused {
        String prefix = option.isEmpty() ? "" : option + ": ";
        if (target.toString().isEmpty() || target.toAbsolutePath().getFileName() == null) {
            throw new Refused(prefix + "the path '" + target + "' names no file; name one");
        }
        Path folder = target.toAbsolutePath().getParent();
        if (!Files.isDirectory(folder)) {
            throw new Refused(prefix + target + ": " + (Files.exists(folder) ? folder + " is not a folder"
                    : "its folder " + folder + " does not exist") + "; nothing was written");
        }
        if (!Files.isWritable(folder)) {
            throw new Refused(prefix + target + ": cannot write into " + folder + ": permission denied");
        }
        try {
            AtomicFiles.refuseUnlessRegular(target);
        } catch (IOException e) {
            throw new Refused(prefix + e.getMessage());
        }
        if (isRunFolder(folder)) {
            throw new Refused(prefix + target + " is in the run folder " + folder + ", which only its run writes;"
                    + " choose another folder");
        }
        for (Path input : inputs) {
            if (input != null && sameFile(target, input)) {
                throw new Refused(prefix + target + " is also an input of this command; choose another file");
            }
        }
    }

    /** Refuses {@code target} as an output of a command that reads {@code reads}, by the rule above. */
    public static void check(String option, Path target, ReadFiles reads) throws Refused {
        check(option, target, reads.list());
    }

    /** Checks {@code target} as {@link #check} does, then writes it atomically. */
    public static void write(String option, Path target, ReadFiles reads, byte[] content) throws IOException {
        write(option, target, reads.list(), content);
    }

    /** Checks {@code target} as {@link #check} does, then writes it atomically (see {@link AtomicFiles}). */
    public static void write(String option, Path target, Collection<Path> inputs, byte[] content) throws IOException {
        check(option, target, inputs);
        AtomicFiles.write(target, content);
    }

    /** Whether {@code folder} is a run's: it holds a run's settings or its lock (a run being created has only the lock). */
    public static boolean isRunFolder(Path folder) {
        return Files.exists(folder.resolve(RunFolder.SETTINGS), LinkOption.NOFOLLOW_LINKS)
                || Files.exists(folder.resolve(RunFolder.LOCK), LinkOption.NOFOLLOW_LINKS);
    }

    /** Whether two paths name one file: the same path, or (both existing) the same file through links. */
    public static boolean sameFile(Path a, Path b) {
        if (a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize())) {
            return true;
        }
        try {
            return Files.exists(a) && Files.exists(b) && Files.isSameFile(a, b);
        } catch (IOException e) {
            return false;
        }
    }
}
