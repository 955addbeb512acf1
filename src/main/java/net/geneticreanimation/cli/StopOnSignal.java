package net.geneticreanimation.cli;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * Turns Ctrl-C (SIGINT) or SIGTERM into an interrupt of the thread running an evolution, and
 * holds the JVM open until that thread has said how far it got. The JVM runs shutdown hooks
 * and then halts, so the hook waits for {@link #close}, which the command calls once its
 * message is printed; a run thread that does not answer within {@link #GRACE_SECONDS} is cut
 * off, which is safe too, since every file is written atomically.
 *
 * <p>Use one per run, from the thread it interrupts, in a try-with-resources. Thread-safe.
 */
final class StopOnSignal implements AutoCloseable {
    static final long GRACE_SECONDS = 10;
    private static final long REPEAT_MILLISECONDS = 100;

    private final CountDownLatch done = new CountDownLatch(1);
    private final Thread hook;
    private volatile boolean signalled;

    /** Starts listening: a signal from now on interrupts the calling thread. */
    StopOnSignal() {
        Thread worker = Thread.currentThread();
        hook = new Thread(() -> {
            signalled = true;
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(GRACE_SECONDS);
            try {
                // Again and again until the run answers: library code the run calls may swallow an
                // interrupt (under load, a recording run was once seen to ignore the one interrupt
                // and go on to its end), and one lost interrupt must not let the run go on.
                do {
                    worker.interrupt();
                } while (!done.await(REPEAT_MILLISECONDS, TimeUnit.MILLISECONDS) && System.nanoTime() < deadline);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "stop-on-signal");
        Runtime.getRuntime().addShutdownHook(hook);
    }

    /**
     * Whether a signal came: whatever the run thread failed with since is the stop's doing, and
     * must be reported before {@link #close}, which lets the JVM end.
     */
    boolean signalled() {
        return signalled;
    }

    /** The run thread is done (and has printed what it had to): lets the JVM go, or stops listening. */
    @Override
    public void close() {
        done.countDown();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // The hook is running or has run: nothing to remove.
        }
    }
}
