package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.List;
import java.util.function.Supplier;
import javax.swing.JComponent;
import net.geneticreanimation.render.WorldPainter;
import net.geneticreanimation.render.WorldPicking;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * The world on screen: the current {@link ReplayFrame}, drawn by {@link WorldPainter}, with
 * the other animals of its generation when those are shown. The view follows the animal at any
 * zoom: the mouse wheel or Ctrl+= and Ctrl+- zoom in and out, Ctrl+0 goes back to the
 * original's 250 px of height. Dragging with the mouse moves the view away from the animal (it
 * then keeps that offset as the animal moves); F follows the animal again. Confined to the Event
 * Dispatch Thread.
 */
final class WorldView extends JComponent {
    /** Zoom limits: from twice the original's height in view to a 100 px tall close-up. */
    static final double MIN_ZOOM = 0.5;
    static final double MAX_ZOOM = 2.5;
    private static final double WHEEL_STEP = 1.15;
    /** What a newcomer sees first: how to get an animal onto this empty stage. */
    static final List<String> START_HINT = List.of("Press F5 to evolve animals with the settings on the left, Ctrl+R to",
            "open a run folder, or Ctrl+O to replay a saved genome (try recordings/tumbler/best.txt).");
    /** While the first generation of a run is evaluated, nothing can be replayed yet. */
    static final List<String> EVOLVING_HINT = List.of("Evolving the first generation: its best animal appears here as soon",
            "as every animal of it is evaluated.");
    /** While a run another process writes has no generation yet. */
    static final List<String> WATCHING_HINT = List.of("Watching the run: its best animal appears here as soon as",
            "its first generation is written.");
    private List<String> hint = START_HINT;
    private final Supplier<List<ReplayFrame>> others;
    private WorldPainter painter = new WorldPainter(WorldPainter.ORIGINAL_VIEW_HEIGHT_PX, true);
    private double zoom = 1;
    private ReplayFrame frame;
    private final SoftwareBuffer buffer = new SoftwareBuffer();
    /** How far the user dragged the view from where it follows the animal, in original pixels. */
    private double panXPx;
    private double panYPx;
    private java.awt.Point dragFrom;
    /** The animal's joint ringed (the one the brain node under the pointer drives), or -1. */
    private int highlightedJoint = -1;

    /** Whether debug drawing is shown, and the track whose tracked part's path it draws. */
    private java.util.function.BooleanSupplier debug = () -> false;
    private Supplier<net.geneticreanimation.sim.ReplayTrack> debugTrack = () -> null;
    private final net.geneticreanimation.render.TrackedPath path = new net.geneticreanimation.render.TrackedPath();

    /** Draws the debug overlay while {@code shown} says so, the path of {@code track}'s tracked part with it. */
    void setDebug(java.util.function.BooleanSupplier shown, Supplier<net.geneticreanimation.sim.ReplayTrack> track) {
        debug = shown;
        debugTrack = track;
    }

    /** Told which of the others was clicked (its position among them). */
    private java.util.function.IntConsumer onPick = k -> { };

    /** Which of the frames beside the shown one lies under ({@code x}, {@code y}) as drawn now, or -1. */
    int otherAt(int x, int y) {
        return WorldPicking.otherAt(painter, getWidth(), getHeight(), frame, frame == null ? List.of() : others.get(),
                panXPx, panYPx, x, y);
    }

    /** Tells {@code then} which of the others a click picks (its position among the frames beside the shown one). */
    void onPick(java.util.function.IntConsumer then) {
        onPick = then;
    }

    /** @param others the frames to draw beside the shown one, at its step */
    WorldView(Supplier<List<ReplayFrame>> others) {
        this.others = others;
        setName("world");
        setPreferredSize(new Dimension(800, 250));
        setMinimumSize(new Dimension(320, 100));
        setOpaque(true);
        // Focus here, not in a settings field, lets the one-key replay shortcuts work.
        setFocusable(true);
        addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
                dragFrom = e.getPoint();
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                dragFrom = null;
            }

            @Override
            public void mouseClicked(MouseEvent e) {
                int k = otherAt(e.getX(), e.getY());
                if (k >= 0) {
                    onPick.accept(k);
                }
            }
        });
        addMouseMotionListener(new MouseAdapter() {
            @Override
            public void mouseDragged(MouseEvent e) {
                if (dragFrom != null && getHeight() > 0) {
                    // The world moves with the pointer: the view moves the other way.
                    double screenPxPerWorldPx = getHeight() / painter.viewHeightPx();
                    pan(-(e.getX() - dragFrom.x) / screenPxPerWorldPx, -(e.getY() - dragFrom.y) / screenPxPerWorldPx);
                    dragFrom = e.getPoint();
                }
            }
        });
        addMouseWheelListener(e -> zoomBy(Math.pow(WHEEL_STEP, -e.getPreciseWheelRotation())));
    }

    void show(ReplayFrame next) {
        frame = next;
        if (!paintOnScreen()) {
            repaint();
        }
    }

    /**
     * Draws the frame straight onto the window, past Swing's back buffer, as the jbox2d
     * testbed draws its frames: the world changes every frame, and the back buffer's extra
     * copy of each frame cost the X server and the Swing thread time taken from evolution
     * (measured in docs/history/performance.md). Swing still paints the view through its
     * buffer whenever it repaints the window. Nothing Swing draws lies over the view: the
     * window's pop-ups are windows of their own ({@link MainWindow}), so this cannot draw over
     * them.
     *
     * @return false if the view is not on screen, and must wait for Swing's next repaint
     */
    private boolean paintOnScreen() {
        if (!isShowing() || getWidth() <= 0 || getHeight() <= 0) {
            return false;
        }
        Graphics screen = getGraphics();
        if (screen == null) {
            return false;
        }
        try {
            buffer.paint(this, screen, this::paintWorld);
        } finally {
            screen.dispose();
        }
        return true;
    }

    ReplayFrame frame() {
        return frame;
    }

    /** Zooms in ({@code factor} above 1) or out, within the limits, keeping the animal in view. */
    void zoomBy(double factor) {
        setZoom(zoom * factor);
    }

    void setZoom(double next) {
        double limited = Math.max(MIN_ZOOM, Math.min(MAX_ZOOM, next));
        if (limited != zoom) {
            zoom = limited;
            painter = new WorldPainter(WorldPainter.ORIGINAL_VIEW_HEIGHT_PX / zoom, true);
            repaint();
        }
    }

    double zoom() {
        return zoom;
    }

    /** The lines shown while nothing is replayed. */
    void setHint(List<String> lines) {
        if (!lines.equals(hint)) {
            hint = List.copyOf(lines);
            if (frame == null) {
                repaint();
            }
        }
    }

    List<String> hint() {
        return hint;
    }

    /** Moves the view by {@code dxPx}, {@code dyPx} original pixels away from where it follows the animal. */
    void pan(double dxPx, double dyPx) {
        panXPx += dxPx;
        panYPx += dyPx;
        repaint();
    }

    /** Rings joint {@code joint} of the animal (0: its first joint), or none with -1. */
    void setHighlightedJoint(int joint) {
        if (joint != highlightedJoint) {
            highlightedJoint = joint;
            repaint();
        }
    }

    int highlightedJoint() {
        return highlightedJoint;
    }

    /** Follows the animal again, undoing any drag. */
    void follow() {
        panXPx = 0;
        panYPx = 0;
        repaint();
    }

    /** Whether the view was dragged away from the animal. */
    boolean panned() {
        return panXPx != 0 || panYPx != 0;
    }

    @Override
    protected void paintComponent(Graphics g) {
        buffer.paint(this, g, this::paintWorld);
    }

    private void paintWorld(Graphics2D g2) {
        painter.paint(g2, getWidth(), getHeight(), frame, frame == null ? List.of() : others.get(), panXPx, panYPx,
                highlightedJoint);
        if (frame != null && debug.getAsBoolean()) {
            net.geneticreanimation.sim.ReplayTrack track = debugTrack.get();
            double[] trail = track != null && track.available() > frame.step() ? path.upTo(track, frame.step())
                    : new double[0];
            net.geneticreanimation.render.DebugOverlay.paint(g2, painter, getWidth(), getHeight(), frame, panXPx,
                    panYPx, trail);
        }
        if (frame != null && panned()) {
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g2.setColor(WorldPainter.TEXT);
            g2.setFont(getFont().deriveFont(Font.PLAIN, 12f));
            g2.drawString("Dragged away from the " + frame.body().singular() + ": F follows it again",
                    6, 36);
        }
        if (frame == null) {
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g2.setColor(WorldPainter.TEXT);
            g2.setFont(getFont().deriveFont(Font.PLAIN, 14f));
            FontMetrics metrics = g2.getFontMetrics();
            int y = getHeight() / 3;
            for (String line : hint) {
                g2.drawString(line, Math.max(4, (getWidth() - metrics.stringWidth(line)) / 2), y);
                y += metrics.getHeight();
            }
        }
    }
}
