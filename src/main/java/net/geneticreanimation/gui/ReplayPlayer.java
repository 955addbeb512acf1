package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Consumer;
import java.util.function.Function;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * Plays a {@link ReplayTrack}: a replay thread simulates the track at full speed, and a
 * {@link FrameClock} (in the window a Swing timer) moves the shown step forward by the speed's
 * steps per frame, 60 times a second, never past what is simulated. So the Event Dispatch
 * Thread only reads finished frames; it never simulates and never waits.
 *
 * <p>Confined to the Event Dispatch Thread (or the one thread that drives its clock), apart
 * from the replay thread it owns.
 */
final class ReplayPlayer {
    private final ExecutorService simulator;
    /** 17, 17 and 16 ms: three frames in 50 ms, 60 frames/s exactly, with a timer that counts whole ms. */
    private static final int[] FRAME_DELAYS_MS = {17, 17, 16};
    /** Frames per second while a run evolves: cinema's 24. */
    static final int RUN_FRAMES_PER_SECOND = 24;
    /** 42, 42 and 41 ms: 24 frames/s exactly. */
    private static final int[] RUN_RATE_FRAME_DELAYS_MS = {42, 42, 41};

    private final FrameClock timer;
    private int frames;
    private boolean runRate;
    private final List<Consumer<ReplayFrame>> views = new ArrayList<>();
    private final List<Runnable> stateListeners = new ArrayList<>();
    private final Runnable onEnd;
    private ReplayTrack track;
    private List<ReplayTrack> companions = List.of();
    private Future<?> simulation;
    private ReplaySpeed speed = ReplaySpeed.NORMAL;
    private int step;
    private boolean playing;
    private boolean announcedEnd;

    /** A player on a Swing timer, simulating on a replay thread of its own; {@code onEnd} as below. */
    ReplayPlayer(Runnable onEnd) {
        this(onEnd, FrameClock::swing, Executors.newSingleThreadExecutor(task -> {
            Thread thread = new Thread(task, "replay");
            thread.setDaemon(true);
            return thread;
        }));
    }

    /**
     * @param onEnd     told once when a replay has shown its last step
     * @param clock     makes the clock that calls its argument once a frame
     * @param simulator where tracks are simulated; shut down by {@link #dispose}
     */
    ReplayPlayer(Runnable onEnd, Function<Runnable, FrameClock> clock, ExecutorService simulator) {
        this.onEnd = onEnd;
        this.simulator = simulator;
        this.timer = clock.apply(this::tick);
        timer.setDelay(frameDelayMs(0, false));
    }

    /** {@code view} is shown each frame as it comes up, and null when the replay is cleared. */
    void addView(Consumer<ReplayFrame> view) {
        views.add(view);
    }

    /** {@code listener} is told when playing, speed, step or track change. */
    void addStateListener(Runnable listener) {
        stateListeners.add(listener);
    }

    private void stateChanged() {
        stateListeners.forEach(Runnable::run);
    }

    /** Starts playing {@code next} from its first step; the previous replay is abandoned. */
    void play(ReplayTrack next) {
        play(next, List.of());
    }

    /**
     * Starts playing {@code next} from its first step with {@code others} shown beside it at
     * the same step (say, the rest of its generation); the previous replay is abandoned. The
     * others are simulated after {@code next}, on the same thread, so it shows at once; tracks
     * already simulated (kept while their generation was evaluated) are shown as they are.
     */
    void play(ReplayTrack next, List<ReplayTrack> others) {
        if (simulation != null) {
            simulation.cancel(true);
        }
        track = next;
        companions = List.copyOf(others);
        simulation = simulator.submit(() -> {
            try {
                simulateIfNew(next);
                for (ReplayTrack other : others) {
                    simulateIfNew(other);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
        step = 0;
        announcedEnd = false;
        playing = true;
        timer.start();
        stateChanged();
    }

    /** Stops and forgets the replay: the views show nothing until the next {@link #play}. */
    void clear() {
        if (simulation != null) {
            simulation.cancel(true);
            simulation = null;
        }
        track = null;
        companions = List.of();
        step = 0;
        playing = false;
        timer.stop();
        views.forEach(view -> view.accept(null));
        stateChanged();
    }

    private static void simulateIfNew(ReplayTrack track) throws InterruptedException {
        if (track.available() == 0) {
            track.simulate();
        }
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
        stateChanged();
    }

    void restart() {
        if (track == null) {
            return;
        }
        step = 0;
        announcedEnd = false;
        playing = true;
        timer.start();
        stateChanged();
    }

    /**
     * Shows step {@code target} (within what is simulated so far), playing on from there if it
     * was playing. The frame shown is the track's own at that step, so seeking is exact: the
     * same as a replay played to that step.
     */
    void seek(int target) {
        if (track == null || track.available() == 0) {
            return;
        }
        step = Math.max(0, Math.min(target, track.available() - 1));
        if (step < track.lastStep()) {
            announcedEnd = false;
        }
        show();
        stateChanged();
    }

    /** Pauses, then shows the step {@code delta} steps on (or back), within what is simulated. */
    void stepBy(int delta) {
        if (track == null) {
            return;
        }
        playing = false;
        timer.stop();
        seek((int) Math.max(Integer.MIN_VALUE, Math.min(Integer.MAX_VALUE, (long) step + delta)));
    }

    void setSpeed(ReplaySpeed newSpeed) {
        speed = newSpeed;
        stateChanged();
    }

    ReplaySpeed speed() {
        return speed;
    }

    /**
     * Whether frames come at {@value #RUN_FRAMES_PER_SECOND} a second instead of 60, each then
     * showing 2.5 times the steps, so every speed keeps its pace: while a run evolves in the
     * window, where each frame drawn is time taken from evolution (see docs/performance.md).
     */
    void setRunRate(boolean on) {
        runRate = on;
    }

    boolean playing() {
        return playing;
    }

    ReplayTrack track() {
        return track;
    }

    /**
     * The frames of the tracks shown beside the replay, at the step shown (or their last, if
     * their life ended sooner); those not simulated that far yet are left out.
     */
    List<ReplayFrame> companionFrames() {
        List<ReplayFrame> frames = new ArrayList<>(companions.size());
        shownCompanions.clear();
        for (int t = 0; t < companions.size(); t++) {
            ReplayTrack other = companions.get(t);
            int ready = other.available();
            if (ready > step || (other.complete() && ready > 0)) {
                frames.add(other.frame(Math.min(step, ready - 1)));
                shownCompanions.add(t);
            }
        }
        return frames;
    }

    /** Which track beside the replay frame {@code k} of the latest {@link #companionFrames} is, or -1. */
    int companionShown(int k) {
        return k >= 0 && k < shownCompanions.size() ? shownCompanions.get(k) : -1;
    }

    private final List<Integer> shownCompanions = new ArrayList<>();

    /** How many tracks are shown beside the replay. */
    int companions() {
        return companions.size();
    }

    /** The step shown now. */
    int step() {
        return step;
    }

    /** Whether the replay shows its last step and has no more to show. */
    boolean atEnd() {
        return track != null && track.complete() && step >= track.lastStep();
    }

    /**
     * How long, in seconds at the speed shown, until the replay shows its last step: 0 when
     * nothing plays or it is at its end, infinite while it is paused before its end. Counts
     * the whole life span (a broken life may end sooner).
     */
    double secondsLeft() {
        if (track == null || atEnd()) {
            return 0;
        }
        if (!playing) {
            return Double.POSITIVE_INFINITY;
        }
        return secondsLeft(track.lifespan(), step, speed);
    }

    /** How long a replay showing {@code step} of {@code lifespan} takes to its end at {@code speed}, in seconds. */
    static double secondsLeft(int lifespan, int step, ReplaySpeed speed) {
        double stepsPerSecond = (double) speed.stepsPerFrame() * ReplaySpeed.FRAMES_PER_SECOND;
        return Math.max(0, lifespan - step) / stepsPerSecond;
    }

    /** Shows the last step of the current replay at once, once it is simulated; for scripted screenshots. */
    void showEnd() {
        if (track != null && track.complete()) {
            step = track.lastStep();
            playing = false;
            show();
            stateChanged();
        }
    }

    private void tick() {
        frames++;
        timer.setDelay(frameDelayMs(frames, runRate));
        if (track == null) {
            timer.stop();
            return;
        }
        int available = track.available();
        if (playing && available > 0) {
            step = nextStep(step, speed, runRate, available);
        }
        show();
        if (atEnd()) {
            playing = false;
            timer.stop();
            stateChanged();
            if (!announcedEnd) {
                announcedEnd = true;
                onEnd.run();
            }
        } else if (!playing) {
            timer.stop();
        }
    }

    /** How long frame {@code frame} shows, in ms, at 60 frames/s or at the {@code runRate}'s 24. */
    static int frameDelayMs(int frame, boolean runRate) {
        int[] delays = runRate ? RUN_RATE_FRAME_DELAYS_MS : FRAME_DELAYS_MS;
        return delays[frame % delays.length];
    }

    /**
     * The step to show one frame after {@code step}: the speed's steps on (2.5 times as many
     * at the {@code runRate}: every speed's steps per frame are even), never past the last simulated.
     */
    static int nextStep(int step, ReplaySpeed speed, boolean runRate, int available) {
        long steps = runRate ? speed.stepsPerFrame() * 5L / 2 : speed.stepsPerFrame();
        return (int) Math.min(step + steps, available - 1L);
    }

    private void show() {
        if (track.available() > step) {
            ReplayFrame frame = track.frame(step);
            views.forEach(view -> view.accept(frame));
        }
    }

    /** Stops the timer and the replay thread. */
    void dispose() {
        timer.stop();
        simulator.shutdownNow();
    }
}
