package net.geneticreanimation.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.FileSystemLoopException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;

/**
 * Reads a file the program was given, once and whole, within a size limit, and only if it is
 * something that ends: a regular file, or a pipe named through a file descriptor
 * ({@code /dev/stdin}, or {@code <(command)} in a shell, which the shell names
 * {@code /dev/fd/N}), read up to the limit and refused beyond it. Anything else (a named FIFO,
 * which would wait forever for a writer, a device such as {@code /dev/zero}, which never ends
 * and whose size reads as 0, a socket, a folder) is refused at once, before it is opened.
 * Stateless and thread-safe.
 */
public final class InputFiles {
    private InputFiles() {
    }

    /**
     * The bytes of {@code file}, a {@code what} (e.g. "settings file"), as they are.
     *
     * @throws InputFileException naming the file, if it is missing, not something that ends,
     *                            larger than {@code maxBytes}, or cannot be read
     */
    public static byte[] read(Path file, long maxBytes, String what) throws InputFileException {
        BasicFileAttributes attributes = attributes(file);
        if (attributes.isDirectory()) {
            throw new InputFileException(file, 0, "is a folder, not " + article(what) + " " + what);
        }
        boolean pipe = !attributes.isRegularFile();
        if (pipe && !isDescriptor(file)) {
            throw new InputFileException(file, 0, "is not a regular file (a FIFO, device or socket); " + article(what) + " " + what
                    + " must be one (a pipe is read when given as /dev/stdin or <(command))");
        }
        if (!pipe && attributes.size() > maxBytes) {
            throw new InputFileException(file, 0, tooLarge(attributes.size() + " bytes", maxBytes, what));
        }
        try (InputStream in = Files.newInputStream(file)) {
            // One byte more than allowed tells a stream at the limit from one beyond it.
            byte[] bytes = in.readNBytes((int) Math.min(maxBytes + 1, Integer.MAX_VALUE - 8));
            if (bytes.length > maxBytes) {
                throw new InputFileException(file, 0, tooLarge("more than " + maxBytes + " bytes", maxBytes, what));
            }
            return bytes;
        } catch (NoSuchFileException e) {
            throw new InputFileException(file, 0, "no such file");
        } catch (IOException e) {
            throw new InputFileException(file, 0, "cannot read: " + AtomicFiles.reason(e), e);
        }
    }

    private static String tooLarge(String size, long maxBytes, String what) {
        return "is too large for " + article(what) + " " + what + " (" + size + "; at most " + maxBytes + ")";
    }

    private static String article(String what) {
        return "aeiou".indexOf(what.charAt(0)) >= 0 ? "an" : "a";
    }

    /** What {@code file} is, following links; a missing file, a dangling link and a loop of links are refused. */
    private static BasicFileAttributes attributes(Path file) throws InputFileException {
        try {
            return Files.readAttributes(file, BasicFileAttributes.class);
        } catch (NoSuchFileException e) {
            throw new InputFileException(file, 0, Files.isSymbolicLink(file)
                    ? "is a symbolic link that leads nowhere (its target is missing)" : "no such file");
        } catch (FileSystemLoopException e) {
            throw new InputFileException(file, 0, "is a loop of symbolic links");
        } catch (IOException e) {
            if (Files.isSymbolicLink(file) && !Files.exists(file)) {
                throw new InputFileException(file, 0, "is a symbolic link that leads nowhere (its target is missing,"
                        + " or links form a loop)");
            }
            throw new InputFileException(file, 0, "cannot read: " + AtomicFiles.reason(e), e);
        }
    }

    /** Whether {@code file} names an open file descriptor: how shells and users hand over a pipe on purpose. */
    static boolean isDescriptor(Path file) {
        String name = file.toString();
        return name.equals("/dev/stdin") || name.startsWith("/dev/fd/")
                || name.startsWith("/proc/self/fd/");
    }
}
