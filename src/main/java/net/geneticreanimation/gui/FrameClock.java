package net.geneticreanimation.gui;

import javax.swing.Timer;

/**
 * What moves a replay on by one frame at a time: in the window a {@link Timer} on the Event
 * Dispatch Thread; in a test, a clock stepped by hand. Not thread-safe: used on one thread.
 */
interface FrameClock {
    /** Starts ticking (again), after the current delay. */
    void start();

    void stop();

    /** The delay before the next tick, in ms. */
    void setDelay(int ms);

    /** A Swing timer that calls {@code tick} on the Event Dispatch Thread, coalescing late ticks. */
    static FrameClock swing(Runnable tick) {
        Timer timer = new Timer(17, e -> tick.run());
        timer.setCoalesce(true);
        return new FrameClock() {
            @Override
            public void start() {
                timer.start();
            }

            @Override
            public void stop() {
                timer.stop();
            }

            @Override
            public void setDelay(int ms) {
                timer.setDelay(ms);
            }
        };
    }
}
