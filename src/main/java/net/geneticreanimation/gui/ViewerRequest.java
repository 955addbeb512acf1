package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.SavedGenome;

/**
 * How to open the viewer: with which settings and views, what it opens at once (one {@link
 * Opening}, so no request holds two), and whether it is scripted. Immutable.
 *
 * @param settings      the settings the window starts with (editable until a run starts)
 * @param threads       evaluation threads, at least 1
 * @param opening       what the window does at once
 * @param screenshot    where to save a picture of the window once the run is done, or empty
 * @param exitWhenDone  close the window once the run is done (and the screenshot saved)
 * @param version       the program's version, written into run folders
 * @param views         the optional views shown from the start
 */
public record ViewerRequest(RunConfig settings, int threads, Opening opening, Optional<Path> screenshot,
                            boolean exitWhenDone, String version, Set<View> views) {
    /** What the window does at once: one of these. */
    public sealed interface Opening {
    }

    /** Nothing yet: the first run (when the user starts it, or at once when scripted) writes into {@code runFolder}, or a new folder if empty. */
    public record Fresh(Optional<Path> runFolder) implements Opening {
        public Fresh {
            Objects.requireNonNull(runFolder, "runFolder");
        }
    }

    /** Replays a saved genome, its settings in the fields. */
    public record Replay(SavedGenome genome) implements Opening {
        public Replay {
            Objects.requireNonNull(genome, "genome");
        }
    }

    /** Continues a run cut short, with its own settings. */
    public record Resume(RunHistory run) implements Opening {
        public Resume {
            Objects.requireNonNull(run, "run");
        }
    }

    /** Shows a run folder, writing nothing. */
    public record Show(RunHistory run) implements Opening {
        public Show {
            Objects.requireNonNull(run, "run");
        }
    }

    public ViewerRequest {
        views = Set.copyOf(views);
        Objects.requireNonNull(settings, "settings");
        Objects.requireNonNull(opening, "opening");
        Objects.requireNonNull(screenshot, "screenshot");
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + threads);
        }
    }

    /** A window with {@code settings} in its fields, whose first run writes into {@code runFolder} (or a new folder). */
    public static ViewerRequest starting(RunConfig settings, int threads, Optional<Path> runFolder, String version) {
        return new ViewerRequest(settings, threads, new Fresh(runFolder), Optional.empty(), false, version, Set.of());
    }

    /** A window replaying {@code saved}, its settings in the fields. */
    public static ViewerRequest replaying(SavedGenome saved, int threads, String version) {
        return new ViewerRequest(saved.config(), threads, new Replay(saved), Optional.empty(), false, version,
                Set.of());
    }

    /** A window that shows the run {@code history} at once, writing nothing. */
    public static ViewerRequest showing(RunHistory history, int threads, String version) {
        return new ViewerRequest(history.config(), threads, new Show(history), Optional.empty(), false, version,
                Set.of());
    }

    /** A window that continues the run cut short {@code history} at once. */
    public static ViewerRequest resuming(RunHistory history, int threads, String version) {
        return new ViewerRequest(history.config(), threads, new Resume(history), Optional.empty(), false, version,
                Set.of());
    }

    /** This request with {@code shown} views shown from the start. */
    public ViewerRequest showingViews(Set<View> shown) {
        return new ViewerRequest(settings, threads, opening, screenshot, exitWhenDone, version, shown);
    }

    /** This request scripted: a picture saved to {@code screenshotTo} once the run is done, and the window closed then if {@code exit}. */
    public ViewerRequest scripted(Optional<Path> screenshotTo, boolean exit) {
        return new ViewerRequest(settings, threads, opening, screenshotTo, exit, version, views);
    }

    /** Where the first run writes, or empty for a new folder under the installation's runs folder. */
    public Optional<Path> runFolder() {
        return opening instanceof Fresh fresh ? fresh.runFolder() : Optional.empty();
    }

    /** Whether the window acts at once, without waiting for the user: when scripted. */
    public boolean startsAtOnce() {
        return screenshot.isPresent() || exitWhenDone;
    }
}
