package net.geneticreanimation.gui;

import java.lang.reflect.InvocationTargetException;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import javax.swing.SwingUtilities;

/**
 * Opens the viewer window and waits until it is closed. The window is built and lives on the
 * Event Dispatch Thread; the calling thread only waits. Thread-safe.
 */
public final class Viewer {
    private Viewer() {
    }

    /**
     * Shows the window for {@code request} and blocks until it closes.
     *
     * @return the problem that ended a scripted run (e.g. a run folder that could not be
     *         written), or empty if there was none
     */
    public static Optional<String> show(ViewerRequest request) throws InterruptedException {
        CompletableFuture<String> closed = new CompletableFuture<>();
        try {
            SwingUtilities.invokeAndWait(() -> new MainWindow(request, closed::complete).open());
            return Optional.ofNullable(closed.get());
        } catch (InvocationTargetException | ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException("the window failed", cause);
        }
    }
}
