package net.geneticreanimation.io;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.ClosedByInterruptException;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileSystemException;
import java.nio.file.LinkOption;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Writes a file so that readers (and a crash) see either the old content or the new, never a
 * part: the text goes to a temporary file beside the target, is forced to disk, and is then
 * moved over the target in one step. A failed write leaves the old content and no temporary
 * file, and its message names the file. Temporary files are named
 * {@code .<name>.<process>-<count>.tmp}, unique to one write. That is all a crash of the program needs; to survive a
 * power cut as well, {@link #forceFolder} the folder after a batch of writes. Stateless and
 * thread-safe for distinct targets.
 */
public final class AtomicFiles {
    /** Temporary files end in this; a reader of a run folder ignores them. */
    public static final String TEMPORARY_SUFFIX = ".tmp";
    /**
     * Makes temporary names unique within this process; the process id makes them unique among
     * processes, so two writers of one target never share a temporary file.
     */
    private static final AtomicLong TEMPORARY_COUNT = new AtomicLong();
    /** The longest file name, in bytes, of the usual file systems (ext4, XFS, Btrfs, tmpfs). */
    private static final int MAX_NAME_BYTES = 255;

    private AtomicFiles() {
    }

    /**
     * Replaces {@code target}'s content with {@code text} (UTF-8) in one step.
     *
     * @throws ClosedByInterruptException if the calling thread was interrupted: nothing changed
     * @throws IOException naming {@code target}, if it cannot be written (disk full, no permission)
     */
    public static void write(Path target, String text) throws IOException {
        write(target, text.getBytes(StandardCharsets.UTF_8));
    }

    /**
     * Writes binary content, e.g. an image, the same way. Only a regular file (or nothing) is
     * replaced: a symbolic link, a folder, a FIFO or a device is refused and left as it is.
     */
    public static void write(Path target, byte[] content) throws IOException {
        write(target, out -> out.write(content));
    }

    /** Content written as it is made, so that a large file is never held in memory whole. */
    public interface Content {
        /** Writes the content to {@code out}, which is buffered; the caller closes it. */
        void writeTo(OutputStream out) throws IOException;
    }

    /**
     * Writes {@code content} the same way, streamed: the file appears whole, or not at all,
     * once {@code content} has written everything.
     */
    public static void write(Path target, Content content) throws IOException {
        Path absolute = target.toAbsolutePath();
        Path directory = absolute.getParent();
        if (directory == null || absolute.getFileName() == null) {
            throw new IOException(target + ": not a file name");
        }
        refuseUnlessRegular(target);
        Path temporary = directory.resolve(temporaryName(absolute.getFileName().toString()));
        try {
            try (FileChannel channel = FileChannel.open(temporary, StandardOpenOption.CREATE_NEW,
                    StandardOpenOption.WRITE)) {
                OutputStream out = new BufferedOutputStream(Channels.newOutputStream(channel), 1 << 16);
                content.writeTo(out);
                out.flush();
                channel.force(true);
            }
            try {
                Files.move(temporary, absolute, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(temporary, absolute, StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (ClosedByInterruptException e) {
            Files.deleteIfExists(temporary);
            throw e;
        } catch (IOException e) {
            deleteQuietly(temporary);
            throw new IOException(target + ": " + reason(e), e);
        } catch (RuntimeException e) {
            deleteQuietly(temporary);
            throw e;
        }
    }

    /**
     * The temporary file's name for a write of {@code name}: {@code .<name>.<process>-<count>.tmp},
     * with {@code name} cut short (at a character's boundary) where the whole would pass the
     * 255 bytes that file systems allow a name, so that every name valid for the target is
     * valid for its write.
     */
    static String temporaryName(String name) {
        String suffix = "." + ProcessHandle.current().pid() + "-" + TEMPORARY_COUNT.incrementAndGet() + TEMPORARY_SUFFIX;
        int room = MAX_NAME_BYTES - 1 - suffix.length();
        StringBuilder kept = new StringBuilder();
        int bytes = 0;
        for (int i = 0; i < name.length(); ) {
            int codePoint = name.codePointAt(i);
            int size = new String(Character.toChars(codePoint)).getBytes(StandardCharsets.UTF_8).length;
            if (bytes + size > room) {
                break;
            }
            kept.appendCodePoint(codePoint);
            bytes += size;
            i += Character.charCount(codePoint);
        }
        return "." + kept + suffix;
    }

    /**
     * Makes finished moves into {@code directory} durable: once it returns, they survive a power
     * cut. Linux lets a folder be opened and forced; where a platform does not, the moves are
     * still atomic, only not yet on disk, which a crash of the program (as opposed to the
     * machine) never notices. One call covers every move before it, so callers batch.
     */
    public static void forceFolder(Path directory) {
        try (FileChannel channel = FileChannel.open(directory, StandardOpenOption.READ)) {
            channel.force(true);
        } catch (IOException | UnsupportedOperationException e) {
            // Not supported here; see above.
        }
    }

    /**
     * Refuses {@code target} if it exists and is anything but a regular file: replacing a
     * symbolic link, FIFO or device by a regular file would change what it is, for everyone
     * who uses it.
     *
     * @throws IOException naming the target and what it is
     */
    public static void refuseUnlessRegular(Path target) throws IOException {
        BasicFileAttributes attributes;
        try {
            attributes = Files.readAttributes(target, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
        } catch (NoSuchFileException e) {
            return;
        }
        if (!attributes.isRegularFile()) {
            throw new IOException(target + ": is " + kind(attributes) + ", not a regular file; it is left as it is");
        }
    }

    /** What a file that is not a regular one is, in words. */
    static String kind(BasicFileAttributes attributes) {
        if (attributes.isSymbolicLink()) {
            return "a symbolic link";
        }
        if (attributes.isDirectory()) {
            return "a folder";
        }
        return "a special file (a FIFO, socket or device)";
    }

    private static void deleteQuietly(Path temporary) {
        try {
            Files.deleteIfExists(temporary);
        } catch (IOException e) {
            // The write already failed; that is the error worth reporting. A stale temporary
            // file is ignored by every reader and removed when the run resumes.
        }
    }

    /** The problem in words: the JDK's messages for these are a bare path or empty. */
    public static String reason(IOException e) {
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof NoSuchFileException) {
            return "no such file or folder";
        }
        if (e instanceof FileSystemException fs && fs.getReason() != null) {
            return fs.getReason();
        }
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }
}
