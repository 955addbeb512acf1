package net.geneticreanimation.gui;

import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import javax.swing.JComponent;
import javax.swing.Timer;

/**
 * Holds the {@link ViewerModel} still while the pointer moves over a view (the generation list,
 * the chart), so that following the newest generation never changes what is under a pointer
 * about to click; a pointer that rests for {@link #REST_MS} holds nothing, nor one that leaves.
 * Held on a move, not on entering: a window that opens under a resting pointer holds nothing.
 * Confined to the Event Dispatch Thread.
 */
final class PointerHold extends MouseAdapter {
    /** How long a pointer at rest still holds, in milliseconds: long enough to aim and click. */
    static final int REST_MS = 1500;

    /** Hears whether the pointer holds the view. */
    interface Holder {
        void held(boolean held);
    }

    private final Holder holder;
    private final Timer rest;
    private boolean held;

    private PointerHold(Holder holder) {
        this.holder = holder;
        this.rest = new Timer(REST_MS, e -> set(false));
        rest.setRepeats(false);
    }

    /** Makes the pointer over {@code view} hold {@code holder} while it moves. */
    static PointerHold on(JComponent view, Holder holder) {
        PointerHold hold = new PointerHold(holder);
        view.addMouseListener(hold);
        view.addMouseMotionListener(hold);
        return hold;
    }

    @Override
    public void mouseMoved(MouseEvent e) {
        rest.restart();
        set(true);
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        mouseMoved(e);
    }

    @Override
    public void mouseExited(MouseEvent e) {
        rest.stop();
        set(false);
    }

    boolean held() {
        return held;
    }

    private void set(boolean now) {
        if (now != held) {
            held = now;
            holder.held(now);
        }
    }
}
