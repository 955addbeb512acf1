package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * A run folder claimed for writing by this process, so that two runs never write one folder at
 * once (two {@code evolve --out} of the same folder started together, or a forgotten run in
 * another terminal and a resume of it). The claim is an operating-system lock on the folder's
 * own lock file, {@value RunFolder#LOCK}, which holds nothing and which nothing else opens:
 * where locks belong to the process (POSIX), closing any other handle on a locked file would
 * drop the lock, so it cannot sit on a file that replays read. It ends when closed or when the
 * process ends, however it ends, so a killed run never leaves a stale claim; the empty file
 * stays (removing it would let two processes lock two different files of one name). The lock
 * is advisory: it keeps out other instances of this program. Not thread-safe.
 */
public final class RunClaim implements AutoCloseable {
    private final FileChannel channel;

    /** The folder is being written by another run; nothing was changed. */
    public static final class Busy extends IOException {
        public Busy(String message) {
            super(message);
        }
    }

    private RunClaim(FileChannel channel) {
        this.channel = channel;
    }

    /** Claims {@code folder} until the claim is closed; see {@link #take(Path)}. */
    public static RunClaim take(RunFolder folder) throws IOException {
        return take(folder.directory());
    }

    /**
     * Claims the run folder {@code directory}, which must exist, until the claim is closed.
     * Creates its lock file if needed (a folder written before there was one has none).
     *
     * @throws Busy        if another process (or another run in this one) is writing it
     * @throws IOException if its lock file cannot be opened or created
     */
    public static RunClaim take(Path directory) throws IOException {
        Path lockFile = directory.resolve(RunFolder.LOCK);
        AtomicFiles.refuseUnlessRegular(lockFile);
        FileChannel channel;
        try {
            channel = FileChannel.open(lockFile, StandardOpenOption.CREATE, StandardOpenOption.READ,
                    StandardOpenOption.WRITE);
        } catch (IOException e) {
            throw new IOException(lockFile + ": " + AtomicFiles.reason(e), e);
        }
        try {
            FileLock lock = channel.tryLock();
            if (lock == null) {
                throw new Busy(directory + ": another process is writing this run; let it finish or stop it first");
            }
            return new RunClaim(channel);
        } catch (OverlappingFileLockException e) {
            channel.close();
            throw new Busy(directory + ": this program is already writing this run");
        } catch (IOException e) {
            channel.close();
            throw e;
        }
    }

    /**
     * Whether another run is writing {@code directory} now, found without changing the folder
     * (a folder without a lock file has no writer: every writer makes one). For viewers that
     * only read. False too when the lock file cannot be opened for writing here.
     */
    public static boolean held(Path directory) {
        Path lockFile = directory.resolve(RunFolder.LOCK);
        if (!Files.isRegularFile(lockFile, LinkOption.NOFOLLOW_LINKS)) {
            return false;
        }
        try (FileChannel channel = FileChannel.open(lockFile, StandardOpenOption.READ, StandardOpenOption.WRITE)) {
            FileLock lock = channel.tryLock();
            return lock == null;
        } catch (OverlappingFileLockException e) {
            return true;
        } catch (IOException e) {
            return false;
        }
    }

    /** Gives up the claim. */
    @Override
    public void close() throws IOException {
        channel.close();
    }
}
