package net.geneticreanimation.render;

import java.awt.AlphaComposite;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Composite;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.Medium;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.Habitat;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * Draws one {@link ReplayFrame} with Java2D, anti-aliased, in the original's colours: the
 * ground, the wall, the animal of any body (each part a box of its own size and angle, in the
 * window each part touching the ground lighter; its joints where they are; the tracked part
 * marked with a dot, except on the worm, whose front segment is always the tracked one), a
 * distance scale along the ground (in original pixels from the tracked part's start, the unit
 * of fitness), a metre bar, and the fitness so far in the top right corner. The view shows a
 * fixed height of the world (the original window's 250 px unless told otherwise) scaled to
 * the target; it follows the animal's centre (the mean of its parts' centres) to the right and
 * up, and never shows more than the original's 400 px behind the world's centre.
 *
 * <p>Needs no display: it paints into any {@code Graphics2D}, a window's or a
 * {@code BufferedImage}'s. Stateless and thread-safe.
 */
public final class WorldPainter {
    public static final Color BACKGROUND = Palette.BACKGROUND;
    public static final Color GROUND_OUTLINE = new Color(139, 120, 103);
    public static final Color GROUND_FILL = new Color(50, 40, 40);
    /** Any animal's outline and fill: the original worm's colours. */
    public static final Color WORM_OUTLINE = new Color(120, 219, 80);
    public static final Color WORM_FILL = new Color(40, 50, 40);
    /** The joints, lighter than the parts' outline so they read as separate parts. */
    public static final Color JOINT = new Color(200, 240, 170);
    static final double JOINT_RADIUS_PX = 3;
    /** The best of a whole generation, among the others. */
    public static final Color HIGHLIGHT = new Color(250, 230, 120);
    static final Color OTHERS_LABEL = new Color(170, 190, 160);
    /** How opaque the other animals of a whole generation are drawn. */
    public static final float OTHERS_ALPHA = 0.35f;
    /** Each other animal's outline, opaque over the translucent crowd, so each body can be told apart. */
    public static final Color OTHERS_EDGE = new Color(128, 138, 160);
    /** How many of a generation's other animals are labelled with their fitness: the fittest, where there is room. */
    public static final int LABELLED_OTHERS = 5;
    /** A relaxed muscle (at its longest). */
    public static final Color MUSCLE_RELAXED = new Color(230, 200, 180);
    /** A fully contracted muscle. */
    public static final Color MUSCLE_CONTRACTED = new Color(235, 70, 60);
    /** The bristles under a part touching the ground. */
    public static final Color BRISTLE = new Color(255, 160, 40);

    /** A part touching the ground, where contact is shown: a lighter fill in the animal's green. */
    public static final Color CONTACT_FILL = new Color(90, 150, 60);
    public static final Color TEXT = new Color(220, 222, 230);
    /**
     * The dot on the tracked part of any body but the worm, in the text's colour: one the GIF
     * palette holds already, so that the worm's GIFs keep their bytes.
     */
    public static final Color TRACKED_MARK = TEXT;
    static final double TRACKED_MARK_RADIUS_PX = 2.5;
    static final Color SCALE = new Color(139, 120, 103, 200);

    /** The original window: 800 x 250 px, world x = 0 at its centre, 60 px of ground below its top. */
    public static final double ORIGINAL_VIEW_HEIGHT_PX = 250;
    public static final double VIEW_LEFT_PX = -400;
    static final double GROUND_SHOWN_PX = 60;
    /** Room kept above the highest part's centre, px. */
    private static final double HEADROOM_PX = 30;
    /**
     * Room kept above a part's top edge, px. A worm's segment reaches at most 11.2 px above its
     * centre, so for the worm the headroom is {@link #HEADROOM_PX}, as it always was.
     */
    private static final double HEADROOM_ABOVE_TOP_PX = 18;

    private final double viewHeightPx;
    private final boolean showContact;

    /** A painter showing the original window's 250 px of height, ground contact not shown. */
    public WorldPainter() {
        this(ORIGINAL_VIEW_HEIGHT_PX);
    }

    /**
     * A painter showing {@code viewHeightPx} original pixels of height, the bottom
     * {@value #GROUND_SHOWN_PX} of them ground; a smaller height shows the animal larger. Ground
     * contact is not shown, so that pictures keep the original's colours (and GIFs their palette).
     */
    public WorldPainter(double viewHeightPx) {
        this(viewHeightPx, false);
    }

    /**
     * A painter showing {@code viewHeightPx} original pixels of height; with {@code showContact},
     * a part touching the ground is filled with {@link #CONTACT_FILL}.
     */
    public WorldPainter(double viewHeightPx, boolean showContact) {
        if (!(viewHeightPx > GROUND_SHOWN_PX + HEADROOM_PX) || !Double.isFinite(viewHeightPx)) {
            throw new IllegalArgumentException("the view must show more than " + (GROUND_SHOWN_PX + HEADROOM_PX)
                    + " px of height, was " + viewHeightPx);
        }
        this.viewHeightPx = viewHeightPx;
        this.showContact = showContact;
    }

    /** How many original pixels of height the view shows. */
    public double viewHeightPx() {
        return viewHeightPx;
    }

    /** Paints {@code frame} over the whole {@code width} x {@code height} area at the origin of {@code g}. */
    public void paint(Graphics2D g, int width, int height, ReplayFrame frame) {
        paint(g, width, height, frame, List.of());
    }

    /**
     * Paints {@code frame} as {@link #paint(Graphics2D, int, int, ReplayFrame)} does, with the
     * animals of {@code others} (say, the rest of its generation, each simulated in a world of
     * its own) drawn translucent behind it, each labelled with its fitness so far; the view
     * follows {@code frame}'s animal, which is drawn opaque and labelled in the highlight colour.
     */
    public void paint(Graphics2D g, int width, int height, ReplayFrame frame, List<ReplayFrame> others) {
        paint(g, width, height, frame, others, 0, 0);
    }

    /**
     * Paints as {@link #paint(Graphics2D, int, int, ReplayFrame, List)} does, with the view moved
     * {@code panXPx} original pixels right and {@code panYPx} down from where it follows the animal
     * (the window's view, dragged by the user).
     */
    public void paint(Graphics2D g, int width, int height, ReplayFrame frame, List<ReplayFrame> others,
                      double panXPx, double panYPx) {
        paint(g, width, height, frame, others, panXPx, panYPx, -1);
    }

    /**
     * As {@link #paint(Graphics2D, int, int, ReplayFrame, List, double, double)}, with joint
     * {@code joint} of the body (its index; a worm's 0 is between its first two segments; -1:
     * none) ringed in the highlight colour: the joint a brain node drives, pointed at in the
     * brain view.
     */
    public void paint(Graphics2D g, int width, int height, ReplayFrame frame, List<ReplayFrame> others,
                      double panXPx, double panYPx, int joint) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            double zoom = height / viewHeightPx;
            BodyDrawing drawing = frame == null ? null : BodyDrawing.of(frame.body());
            Habitat habitat = frame == null ? Habitat.ORIGINAL : frame.effectors().habitat();
            Camera following = frame == null ? Camera.resting(viewHeightPx)
                    : Camera.following(frame.pose(), drawing, width / zoom, viewHeightPx, habitat.terrain());
            Camera camera = new Camera(following.leftPx() + panXPx, following.topPx() + panYPx);
            if (habitat.medium() == Medium.WATER) {
                WaterPainter.paint(g2, camera, zoom, width, height);
            } else {
                g2.setColor(BACKGROUND);
                g2.fillRect(0, 0, width, height);
            }
            TerrainPainter.paintGround(g2, camera, zoom, width, habitat.terrain());
            if (frame != null) {
                LabelPainter.paintScale(g2, camera, zoom, width, height, frame);
                TaskMarkPainter.paint(g2, camera, zoom, frame, height);
                if (!others.isEmpty()) {
                    Composite opaque = g2.getComposite();
                    g2.setComposite(AlphaComposite.getInstance(AlphaComposite.SRC_OVER, OTHERS_ALPHA));
                    BodyPainter.paintCrowd(g2, camera, zoom, others, drawing);
                    g2.setComposite(opaque);
                }
                BodyPainter.paint(g2, camera, zoom, frame, drawing, showContact);
                if (!others.isEmpty()) {
                    g2.setFont(LabelPainter.labelFont(height));
                    Crowd crowd = Crowd.of(frame, others);
                    List<Rectangle2D> placed = new ArrayList<>();
                    String best = LabelPainter.label(frame) + (crowd.clonesOfBest() > 0 ? " (+" + crowd.clonesOfBest()
                            + " identical under it)" : "");
                    LabelPainter.label(g2, camera, zoom, frame, drawing, best, HIGHLIGHT, placed);
                    for (int index : crowd.labelled()) {
                        ReplayFrame other = others.get(index);
                        LabelPainter.label(g2, camera, zoom, other, drawingOf(other, drawing), LabelPainter.label(other), OTHERS_LABEL, placed);
                    }
                }
                if (joint >= 0 && joint < drawing.joints()) {
                    double[] point = drawing.point(frame.pose(), joint);
                    double ring = Math.max(7, 9 * zoom);
                    g2.setColor(HIGHLIGHT);
                    g2.setStroke(new BasicStroke((float) Math.max(2, zoom * 1.5)));
                    g2.draw(new Ellipse2D.Double(camera.x(point[0], zoom) - ring, camera.y(point[1], zoom) - ring,
                            2 * ring, 2 * ring));
                }
                LabelPainter.paintText(g2, width, height, frame);
            }
        } finally {
            g2.dispose();
        }
    }

    /** The drawing of {@code other}'s body: {@code shown}'s when they share it, as a generation's frames do. */
    static BodyDrawing drawingOf(ReplayFrame other, BodyDrawing shown) {
        return other.body() == shown.body() || other.body().equals(shown.body()) ? shown : BodyDrawing.of(other.body());
    }

    /**
     * Which of a generation's other animals are labelled: the fittest few ({@link #LABELLED_OTHERS}),
     * one per group of identical animals (clones of one genome move alike, so they lie exactly on
     * each other), and how many lie hidden under the best. Immutable.
     *
     * @param labelled     indices into the others, fittest first
     * @param clonesOfBest how many others lie exactly where the best does
     */
    public record Crowd(List<Integer> labelled, int clonesOfBest) {
        public Crowd {
            labelled = List.copyOf(labelled);
        }

        public static Crowd of(ReplayFrame best, List<ReplayFrame> others) {
            // Fittest first, so only the few labelled are compared with each other: drawn every frame.
            List<Integer> order = new ArrayList<>(others.size());
            for (int i = 0; i < others.size(); i++) {
                order.add(i);
            }
            order.sort((a, b) -> Double.compare(others.get(b).fitness(), others.get(a).fitness()));
            int clones = 0;
            List<Integer> labelled = new ArrayList<>(LABELLED_OTHERS);
            for (int i : order) {
                if (samePlace(others.get(i), best)) {
                    clones++;
                } else if (labelled.size() < LABELLED_OTHERS
                        && labelled.stream().noneMatch(j -> samePlace(others.get(i), others.get(j)))) {
                    labelled.add(i);
                }
            }
            return new Crowd(labelled, clones);
        }

        private static boolean samePlace(ReplayFrame a, ReplayFrame b) {
            return java.util.Arrays.equals(a.pose().xPx(), b.pose().xPx())
                    && java.util.Arrays.equals(a.pose().yPx(), b.pose().yPx());
        }
    }

    /** The part of the world in view: its left and top edges in original pixels. */
    record Camera(double leftPx, double topPx) {
        /** The view with nothing to follow: the wall at the left, the ground at the bottom. */
        static Camera resting(double visibleHeightPx) {
            return new Camera(VIEW_LEFT_PX, restingTop(visibleHeightPx));
        }

        private static double restingTop(double visibleHeightPx) {
            return restingTop(visibleHeightPx, PixelScale.GROUND_TOP_PX);
        }

        /** The top that shows {@link #GROUND_SHOWN_PX} below ground whose top is at {@code groundYPx}. */
        private static double restingTop(double visibleHeightPx, double groundYPx) {
            return groundYPx + GROUND_SHOWN_PX - visibleHeightPx;
        }

        /**
         * The view following {@code pose}: its centre (the mean of its parts' centres) in the
         * middle, unless that would show more than the wall; up when a part's centre comes
         * within {@link #HEADROOM_PX} of the top, or its top edge within
         * {@link #HEADROOM_ABOVE_TOP_PX}; on a terrain, with the highest ground in view where the
         * original's ground top would be, so that slopes and steps stay in view.
         */
        static Camera following(Pose pose, BodyDrawing drawing, double visibleWidthPx, double visibleHeightPx) {
            return following(pose, drawing, visibleWidthPx, visibleHeightPx, Terrain.FLAT);
        }

        static Camera following(Pose pose, BodyDrawing drawing, double visibleWidthPx, double visibleHeightPx,
                                Terrain ground) {
            double centre = 0;
            double highest = Double.POSITIVE_INFINITY;
            for (int i = 0; i < pose.parts(); i++) {
                centre += pose.x(i) / pose.parts();
                highest = Math.min(highest, pose.y(i) - Math.max(HEADROOM_PX,
                        drawing.aboveCentre(pose, i) + HEADROOM_ABOVE_TOP_PX));
            }
            double left = Math.max(VIEW_LEFT_PX, centre - visibleWidthPx / 2);
            double groundY = ground.isFlat() ? PixelScale.GROUND_TOP_PX
                    : ground.highestYPx(left, left + visibleWidthPx);
            double top = Math.min(restingTop(visibleHeightPx, groundY), highest);
            return new Camera(left, top);
        }

        double x(double xPx, double zoom) {
            return (xPx - leftPx) * zoom;
        }

        double y(double yPx, double zoom) {
            return (yPx - topPx) * zoom;
        }
    }

}
