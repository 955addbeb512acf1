package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.List;

/**
 * A run folder claimed for writing by this process, so that two runs never write one folder at
 * once (two {@code evolve --out} of the same folder started together, or a forgotten run in
 * another terminal and a resume of it). The claim is an operating-system lock on the folder's
 * own lock file, {@value RunFolder#LOCK}, which holds nothing. Where locks belong to the process
 * (POSIX), closing any other handle this process has on a locked file drops the lock, so this
 * process never opens the lock file of a folder it claims a second time: its claims are kept in
 * a list, asked first by {@link #take} and {@link #held}. The claim ends when closed or when the
 * process ends, however it ends, so a killed run never leaves a stale claim; the empty file
 * stays (removing it would let two processes lock two different files of one name). The lock
 * is advisory: it keeps out other instances of this program. A claim is not thread-safe; the
 * static methods are.
 */
public final class RunClaim implements AutoCloseable {
    /**
     * The claims this process holds, a few at most. Held strongly: a claim nobody closed must not
     * be dropped by the collector (which would close its channel, free its lock file's number
     * for a new file, and leave this list naming that new file as held).
     */
    private static final List<RunClaim> HELD_HERE = new ArrayList<>();

    private final FileChannel channel;
    private final Object key;

    /** The folder is being written by another run; nothing was changed. */
    public static final class Busy extends IOException {
        public Busy(String message) {
            super(message);
        }
    }

    private RunClaim(FileChannel channel, Object key) {
        this.channel = channel;
        this.key = key;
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
        synchronized (HELD_HERE) {
            if (heldHere(lockFile)) {
                throw new Busy(directory + ": this program is already writing this run");
            }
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
                RunClaim claim = new RunClaim(channel, key(lockFile));
                HELD_HERE.add(claim);
                return claim;
            } catch (OverlappingFileLockException e) {
                channel.close();
                throw new Busy(directory + ": this program is already writing this run");
            } catch (IOException e) {
                channel.close();
                throw e;
            }
        }
    }

    /**
     * Whether a run is writing {@code directory} now, this process's or another's, found without
     * changing the folder (a folder without a lock file has no writer: every writer makes one).
     * For viewers that only read. False too when the lock file cannot be opened for writing here.
     */
    public static boolean held(Path directory) {
        Path lockFile = directory.resolve(RunFolder.LOCK);
        if (!Files.isRegularFile(lockFile, LinkOption.NOFOLLOW_LINKS)) {
            return false;
        }
        synchronized (HELD_HERE) {
            if (heldHere(lockFile)) {
                return true; // opening it again here would drop this process's own lock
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
    }

    /** Whether this process holds a claim on {@code lockFile}; call holding {@link #HELD_HERE}. */
    private static boolean heldHere(Path lockFile) {
        try {
            if (!Files.exists(lockFile, LinkOption.NOFOLLOW_LINKS)) {
                return false;
            }
            Object key = key(lockFile);
            return HELD_HERE.stream().anyMatch(claim -> claim.key.equals(key));
        } catch (IOException e) {
            return false;
        }
    }

    private static Object key(Path lockFile) throws IOException {
        Object key = Files.readAttributes(lockFile, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS).fileKey();
        return key != null ? key : lockFile.toRealPath().toString();
    }

    /** Gives up the claim. */
    @Override
    public void close() throws IOException {
        synchronized (HELD_HERE) {
            HELD_HERE.remove(this);
            channel.close();
        }
    }
}
