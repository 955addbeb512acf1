package net.geneticreanimation.gui;

import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.window.EditorWindow;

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

    /**
     * Shows the window for {@code request} (which must not be scripted) with the body editor on
     * {@code draft} over it ({@code gui --edit FILE}), and blocks until the window closes. Scripted
     * by {@code screenshot} and {@code exitWhenDone}: a picture of the editor once it is drawn,
     * then both windows closed.
     *
     * @return the problem that ended the script (the screenshot could not be written), or empty
     */
    public static Optional<String> edit(ViewerRequest request, BodyDraft draft, Optional<Path> file,
                                        Optional<Path> screenshot, boolean exitWhenDone) throws InterruptedException {
        if (request.startsAtOnce()) {
            throw new IllegalArgumentException("the editor's script is its own: the window's request must not start a run");
        }
        CompletableFuture<String> closed = new CompletableFuture<>();
        AtomicReference<MainWindow> window = new AtomicReference<>();
        AtomicReference<String> problem = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> {
                window.set(new MainWindow(request, closed::complete));
                window.get().open();
                EditorWindow editor = window.get().bodies().edit(draft, file);
                if (screenshot.isPresent() || exitWhenDone) {
                    editor.setScripted(true);
                    SwingUtilities.invokeLater(() -> {
                        try {
                            if (screenshot.isPresent()) {
                                editor.saveScreenshot(screenshot.get());
                            }
                        } catch (IOException e) {
                            problem.set("cannot write the screenshot " + screenshot.get() + ": " + e.getMessage());
                        }
                        if (exitWhenDone || problem.get() != null) {
                            editor.dispose();
                            window.get().dispose();
                        }
                    });
                }
            });
            String closedProblem = closed.get();
            window.get().awaitRunEnd();
            return Optional.ofNullable(problem.get() != null ? problem.get() : closedProblem);
        } catch (InvocationTargetException | ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException("the window failed", cause);
        }
    }
}
