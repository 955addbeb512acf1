package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * A run folder claimed for writing by this process, so that two runs never write one folder at
 * once (say, a forgotten run in another terminal and a resume of it). The claim is an
 * operating-system lock on the folder's {@code run.properties}, which nothing rewrites during a
 * run; it ends when closed or when the process ends, however it ends, so a killed run never
 * leaves a stale claim. The lock is advisory: it keeps out other instances of this program.
 *
 * <p>Where locks belong to the process (POSIX), closing any other channel to {@code run.properties}
 * in this process drops the claim: the command line never opens it during a run, but a GUI
 * that replays a genome of the run it is writing (which reads the settings beside it) weakens
 * the protection for the rest of that run, nothing more. Not thread-safe.
 */
public final class RunClaim implements AutoCloseable {
    private final FileChannel channel;

    /** The folder is being written by another run; nothing was changed. */
    public static final class Busy extends IOException {
        Busy(String message) {
            super(message);
        }
    }

    private RunClaim(FileChannel channel) {
        this.channel = channel;
    }

    /**
     * Claims {@code folder} until the claim is closed.
     *
     * @throws Busy        if another process (or another run in this one) is writing it
     * @throws IOException if its {@code run.properties} cannot be opened
     */
    public static RunClaim take(RunFolder folder) throws IOException {
        Path settings = folder.directory().resolve(RunFolder.SETTINGS);
        FileChannel channel = FileChannel.open(settings, StandardOpenOption.READ, StandardOpenOption.WRITE);
        try {
            // One byte far beyond the end: where locks are mandatory (Windows), a lock on the
            // content would stop replays from reading the settings during the run.
            FileLock lock = channel.tryLock(Long.MAX_VALUE - 1, 1, false);
            if (lock == null) {
                throw new Busy(folder.directory() + ": another process is writing this run; let it finish"
                        + " or stop it first");
            }
            return new RunClaim(channel);
        } catch (OverlappingFileLockException e) {
            channel.close();
            throw new Busy(folder.directory() + ": this program is already writing this run");
        } catch (IOException e) {
            channel.close();
            throw e;
        }
    }

    /** Gives up the claim. */
    @Override
    public void close() throws IOException {
        channel.close();
    }
}
