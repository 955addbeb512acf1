package net.geneticreanimation.gui;

import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Consumer;
import javax.swing.Timer;

/**
 * Plays a {@link ReplayTrack}: a replay thread simulates the track at full speed, and a
 * {@link Timer} on the Event Dispatch Thread moves the shown step forward by the speed's steps
 * per frame, 60 times a second, never past what is simulated. So the EDT only reads finished
 * frames; it never simulates and never waits.
 *
 * <p>Confined to the Event Dispatch Thread, apart from the replay thread it owns.
 */
final class ReplayPlayer {
    private final ExecutorService simulator = Executors.newSingleThreadExecutor(task -> {
        Thread thread = new Thread(task, "replay");
        thread.setDaemon(true);
        return thread;
    });
    /** 17, 17 and 16 ms: three frames in 50 ms, 60 frames/s exactly, with a timer that counts whole ms. */
    private static final int[] FRAME_DELAYS_MS = {17, 17, 16};

    private final Timer timer = new Timer(frameDelayMs(0), e -> tick());
    private int frames;
    private final Consumer<ReplayFrame> view;
    private final Runnable onStateChange;
    private final Runnable onEnd;
    private ReplayTrack track;
    private Future<?> simulation;
    private ReplaySpeed speed = ReplaySpeed.NORMAL;
    private int step;
    private boolean playing;
    private boolean announcedEnd;

    /**
     * @param view          shows a frame (null: nothing to show yet)
     * @param onStateChange told when playing, speed or track change
     * @param onEnd         told once when a replay has shown its last step
     */
    ReplayPlayer(Consumer<ReplayFrame> view, Runnable onStateChange, Runnable onEnd) {
        this.view = view;
        this.onStateChange = onStateChange;
        this.onEnd = onEnd;
        timer.setCoalesce(true);
    }

    /** Starts playing {@code next} from its first step; the previous replay is abandoned. */
    void play(ReplayTrack next) {
        if (simulation != null) {
            simulation.cancel(true);
        }
        track = next;
        simulation = simulator.submit(() -> {
            try {
                next.simulate();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
        step = 0;
        announcedEnd = false;
        playing = true;
        timer.start();
        onStateChange.run();
    }

    void togglePlaying() {
        if (track == null) {
            return;
        }
        if (!playing && atEnd()) {
            restart();
            return;
        }
        playing = !playing;
        if (playing) {
            timer.start();
        }
        onStateChange.run();
    }

    void restart() {
        if (track == null) {
            return;
        }
        step = 0;
        announcedEnd = false;
        playing = true;
        timer.start();
        onStateChange.run();
    }

    void setSpeed(ReplaySpeed newSpeed) {
        speed = newSpeed;
        onStateChange.run();
    }

    ReplaySpeed speed() {
        return speed;
    }

    boolean playing() {
        return playing;
    }

    ReplayTrack track() {
        return track;
    }

    /** The step shown now. */
    int step() {
        return step;
    }

    /** Whether the replay shows its last step and has no more to show. */
    boolean atEnd() {
        return track != null && track.complete() && step >= track.lastStep();
    }

    /** Shows the last step of the current replay at once, once it is simulated; for scripted screenshots. */
    void showEnd() {
        if (track != null && track.complete()) {
            step = track.lastStep();
            playing = false;
            show();
            onStateChange.run();
        }
    }

    private void tick() {
        frames++;
        timer.setDelay(frameDelayMs(frames));
        if (track == null) {
            timer.stop();
            return;
        }
        int available = track.available();
        if (playing && available > 0) {
            step = nextStep(step, speed, available);
        }
        show();
        if (atEnd()) {
            playing = false;
            timer.stop();
            onStateChange.run();
            if (!announcedEnd) {
                announcedEnd = true;
                onEnd.run();
            }
        } else if (!playing) {
            timer.stop();
        }
    }

    /** How long frame {@code frame} shows, in ms. */
    static int frameDelayMs(int frame) {
        return FRAME_DELAYS_MS[frame % FRAME_DELAYS_MS.length];
    }

    /** The step to show one frame after {@code step}: the speed's steps on, never past the last simulated. */
    static int nextStep(int step, ReplaySpeed speed, int available) {
        return (int) Math.min((long) step + speed.stepsPerFrame(), available - 1);
    }

    private void show() {
        if (track.available() > step) {
            view.accept(track.frame(step));
        }
    }

    /** Stops the timer and the replay thread. */
    void dispose() {
        timer.stop();
        simulator.shutdownNow();
    }
}
