package net.geneticreanimation.gui;

import java.lang.reflect.InvocationTargetException;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicReference;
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
        AtomicReference<MainWindow> window = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> {
                window.set(new MainWindow(request, closed::complete));
                window.get().open();
            });
            String problem = closed.get();
            // Closing stops a run; let it finish its last write before the program exits.
            window.get().awaitRunEnd();
            return Optional.ofNullable(problem);
        } catch (InvocationTargetException | ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException("the window failed", cause);
        }
    }
}
