package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.SavedGenome;

/**
 * How to open the viewer. Immutable.
 *
 * @param settings      the settings the window starts with (editable until a run starts)
 * @param threads       evaluation threads, at least 1
 * @param runFolder     where the first run writes, or empty for a new folder under the installation's runs folder
 * @param replay        a saved genome to replay at once, or empty
 * @param screenshot    where to save a picture of the window once the run is done, or empty
 * @param exitWhenDone  close the window once the run is done (and the screenshot saved)
 * @param version       the program's version, written into run folders
 * @param resume        a run cut short to continue at once (with its own settings), or empty
 * @param show          a run folder to show at once, writing nothing, or empty
 * @param views         the optional views shown from the start
 */
public record ViewerRequest(RunConfig settings, int threads, Optional<Path> runFolder, Optional<SavedGenome> replay,
                            Optional<Path> screenshot, boolean exitWhenDone, String version,
                            Optional<RunHistory> resume, Optional<RunHistory> show, Set<View> views) {
    public ViewerRequest {
        views = Set.copyOf(views);
        Objects.requireNonNull(settings, "settings");
        Objects.requireNonNull(resume, "resume");
        Objects.requireNonNull(show, "show");
        Objects.requireNonNull(runFolder, "runFolder");
        Objects.requireNonNull(replay, "replay");
        Objects.requireNonNull(screenshot, "screenshot");
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + threads);
        }
    }

    /** A request that resumes no run. */
    public ViewerRequest(RunConfig settings, int threads, Optional<Path> runFolder, Optional<SavedGenome> replay,
                         Optional<Path> screenshot, boolean exitWhenDone, String version) {
        this(settings, threads, runFolder, replay, screenshot, exitWhenDone, version, Optional.empty(),
                Optional.empty(), Set.of());
    }

    /** A request that shows the run {@code history} at once, writing nothing. */
    public static ViewerRequest showing(RunHistory history, int threads, String version) {
        return new ViewerRequest(history.config(), threads, Optional.empty(), Optional.empty(), Optional.empty(),
                false, version, Optional.empty(), Optional.of(history), Set.of());
    }

    /** This request with {@code shown} views shown from the start. */
    public ViewerRequest showingViews(Set<View> shown) {
        return new ViewerRequest(settings, threads, runFolder, replay, screenshot, exitWhenDone, version, resume, show,
                shown);
    }

    /** Whether the window acts at once, without waiting for the user: when scripted. */
    public boolean startsAtOnce() {
        return screenshot.isPresent() || exitWhenDone;
    }
}
