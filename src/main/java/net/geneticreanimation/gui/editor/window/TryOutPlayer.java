package net.geneticreanimation.gui.editor.window;

import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyEditor;
import net.geneticreanimation.gui.editor.TryOut;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.Trial;

/**
 * Try it: drops the body ({@link TryOut}) on a thread of its own, then says what happened and
 * plays the drop back over the canvas (a pose every {@link TryOut#POSE_EVERY} steps, about
 * 30 a second) until the body is edited. A new try stops the one in progress. Confined to the
 * Event Dispatch Thread, but for the drop itself.
 */
final class TryOutPlayer {
    private final BodyEditor editor;
    private final BodyCanvas canvas;
    private final Consumer<String> say;
    private final ExecutorService thread = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "try-out");
        t.setDaemon(true);
        return t;
    });
    private Future<?> trying;
    private Timer playback;
    private TryOut.Result last;
    /** The draft {@link #last} dropped: its drop is shown until the draft changes. */
    private BodyDraft tried;

    TryOutPlayer(BodyEditor editor, BodyCanvas canvas, Consumer<String> say) {
        this.editor = editor;
        this.canvas = canvas;
        this.say = say;
        editor.addListener(() -> {
            if (last != null && !editor.draft().equals(tried)) {
                last = null;
                stopPlayback();
                canvas.showGhost(null);
            }
        });
    }

    /** The latest try's result, while the body is as it was tried; else null. */
    TryOut.Result last() {
        return last;
    }

    /** Drops the draft's body with {@code config} (its settings with the body). */
    void start(RunConfig config) {
        if (trying != null) {
            trying.cancel(true);
        }
        BodyDraft draft = editor.draft();
        say.accept("Trying: dropping the body for " + (int) TryOut.SECONDS + " s...");
        trying = thread.submit(() -> {
            TryOut.Result result = TryOut.drop(config, () -> Thread.currentThread().isInterrupted());
            SwingUtilities.invokeLater(() -> done(draft, config, result));
        });
    }

    private void done(BodyDraft draft, RunConfig config, TryOut.Result result) {
        if (!editor.draft().equals(draft)) {
            return;
        }
        say.accept(words(config, result));
        last = result;
        tried = draft;
        stopPlayback();
        int[] shown = {0};
        playback = new Timer(33, e -> {
            canvas.showGhost(result.poses().get(Math.min(shown[0], result.poses().size() - 1)));
            shown[0]++;
            if (shown[0] >= result.poses().size()) {
                stopPlayback();
            }
        });
        playback.start();
    }

    /** What a try found, in a line: the tracked part's heights and the sane-speed verdict. */
    static String words(RunConfig config, TryOut.Result result) {
        BodyDefinition body = config.blueprint().body();
        String verdict = result.broke()
                ? String.format(Locale.ROOT, "a part broke the sane-speed rule (%.0f px/s) at step %d (%.2f s)",
                Trial.SANE_SPEED_PX_PER_S, result.brokeAt(), result.brokeAt() * config.physics().timeStep())
                : String.format(Locale.ROOT, "no part broke the sane-speed rule (fastest %.0f px/s, allowed %.0f)",
                result.fastest(), Trial.SANE_SPEED_PX_PER_S);
        return String.format(Locale.ROOT, "Tried %.1f s: %s's centre %.1f px above the ground at the start, %.1f at"
                + " the end (lowest %.1f); %s", result.seconds(), body.part(body.tracked()).name(), result.startHeight(),
                result.endHeight(), result.lowest(), verdict);
    }

    private void stopPlayback() {
        if (playback != null) {
            playback.stop();
            playback = null;
        }
    }

    void dispose() {
        thread.shutdownNow();
        stopPlayback();
    }
}
