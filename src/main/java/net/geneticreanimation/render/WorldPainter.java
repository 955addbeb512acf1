package net.geneticreanimation.render;

import java.awt.AlphaComposite;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Composite;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.creature.BodyPlan;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Muscle;
import net.geneticreanimation.creature.Medium;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.render.Palette;
import net.geneticreanimation.sim.Arena;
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
    public static final Color WORM_OUTLINE = new Color(120, 219, 80);
    public static final Color WORM_FILL = new Color(40, 50, 40);
    /** The joints, lighter than the segments' outline so they read as separate parts. */
    public static final Color JOINT = new Color(200, 240, 170);
    static final double JOINT_RADIUS_PX = 3;
    /** The best of a whole generation, among the others. */
    public static final Color HIGHLIGHT = new Color(250, 230, 120);
    static final Color OTHERS_LABEL = new Color(170, 190, 160);
    /** How opaque the other worms of a whole generation are drawn. */
    public static final float OTHERS_ALPHA = 0.35f;
    /** Each other animal's outline, opaque over the translucent crowd, so each body can be told apart. */
    public static final Color OTHERS_EDGE = new Color(128, 138, 160);
    /** How many of a generation's other worms are labelled with their fitness: the fittest, where there is room. */
    public static final int LABELLED_OTHERS = 5;
    /** A relaxed muscle (at its longest). */
    public static final Color MUSCLE_RELAXED = new Color(230, 200, 180);
    /** A fully contracted muscle. */
    public static final Color MUSCLE_CONTRACTED = new Color(235, 70, 60);
    /** The bristles under a segment touching the ground. */
    public static final Color BRISTLE = new Color(255, 160, 40);
    /** A bristle every 5 px of a part's bottom edge: a worm's segment has four. */
    private static final double BRISTLE_SPACING_PX = 5;

    /** A segment touching the ground, where contact is shown: a lighter fill in the worm's green. */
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
    /** Distance scale: a tick every 50 px, a label every 100 px. */
    private static final int TICK_PX = 50;
    private static final int LABEL_PX = 100;
    /** Room kept above the highest part's centre, px. */
    private static final double HEADROOM_PX = 30;
    /**
     * Room kept above a part's top edge, px. A worm's segment reaches at most 11.2 px above its
     * centre, so for the worm the headroom is {@link #HEADROOM_PX}, as it always was.
     */
    private static final double HEADROOM_ABOVE_TOP_PX = 18;
    /** A label's foot lies at least this far above a part's centre, px: a worm segment's height. */
    private static final double LABEL_ABOVE_CENTRE_PX = BodyPlan.SEGMENT_HEIGHT_PX;
    /**
     * Or, above a part reaching higher, this far below its top edge, px (the label's descent
     * keeps its digits clear of it): a worm's segment, at most 11.2 px, never does, so a worm's
     * labels stay where they always were.
     */
    private static final double LABEL_INTO_TOP_PX = 2;

    private final double viewHeightPx;
    private final boolean showContact;

    /** A painter showing the original window's 250 px of height, ground contact not shown. */
    public WorldPainter() {
        this(ORIGINAL_VIEW_HEIGHT_PX);
    }

    /**
     * A painter showing {@code viewHeightPx} original pixels of height, the bottom
     * {@value #GROUND_SHOWN_PX} of them ground; a smaller height shows the worm larger. Ground
     * contact is not shown, so that pictures keep the original's colours (and GIFs their palette).
     */
    public WorldPainter(double viewHeightPx) {
        this(viewHeightPx, false);
    }

    /**
     * A painter showing {@code viewHeightPx} original pixels of height; with {@code showContact},
     * a segment touching the ground is filled with {@link #CONTACT_FILL}.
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
     * worms of {@code others} (say, the rest of its generation, each simulated in a world of
     * its own) drawn translucent behind it, each labelled with its fitness so far; the view
     * follows {@code frame}'s worm, which is drawn opaque and labelled in the highlight colour.
     */
    public void paint(Graphics2D g, int width, int height, ReplayFrame frame, List<ReplayFrame> others) {
        paint(g, width, height, frame, others, 0, 0);
    }

    /**
     * Paints as {@link #paint(Graphics2D, int, int, ReplayFrame, List)} does, with the view moved
     * {@code panXPx} original pixels right and {@code panYPx} down from where it follows the worm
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
            paintWorld(g2, camera, zoom, width, habitat.terrain());
            if (frame != null) {
                paintScale(g2, camera, zoom, width, height, frame);
                if (!others.isEmpty()) {
                    Composite opaque = g2.getComposite();
                    g2.setComposite(AlphaComposite.getInstance(AlphaComposite.SRC_OVER, OTHERS_ALPHA));
                    paintCrowd(g2, camera, zoom, others, drawing);
                    g2.setComposite(opaque);
                }
                paintAnimal(g2, camera, zoom, frame, drawing, showContact);
                if (!others.isEmpty()) {
                    g2.setFont(labelFont(height));
                    Crowd crowd = Crowd.of(frame, others);
                    List<Rectangle2D> placed = new ArrayList<>();
                    String best = label(frame) + (crowd.clonesOfBest() > 0 ? " (+" + crowd.clonesOfBest()
                            + " identical under it)" : "");
                    label(g2, camera, zoom, frame, drawing, best, HIGHLIGHT, placed);
                    for (int index : crowd.labelled()) {
                        ReplayFrame other = others.get(index);
                        label(g2, camera, zoom, other, drawingOf(other, drawing), label(other), OTHERS_LABEL, placed);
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
                paintText(g2, width, height, frame);
            }
        } finally {
            g2.dispose();
        }
    }

    /** The drawing of {@code other}'s body: {@code shown}'s when they share it, as a generation's frames do. */
    private static BodyDrawing drawingOf(ReplayFrame other, BodyDrawing shown) {
        return other.body() == shown.body() || other.body().equals(shown.body()) ? shown : BodyDrawing.of(other.body());
    }

    /** A worm's fitness so far, as its label says it. */
    private static String label(ReplayFrame frame) {
        return frame.failed() ? "broke" : Long.toString(Math.round(frame.fitness()));
    }

    /**
     * {@code text} above the animal's highest part ({@link #LABEL_ABOVE_CENTRE_PX} above its
     * centre, or for a part that reaches higher, at its top), unless it would overlap a label
     * {@code placed} already.
     */
    private static void label(Graphics2D g, Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing,
                              String text, Color colour, List<Rectangle2D> placed) {
        Pose pose = frame.pose();
        double centre = 0;
        double top = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pose.parts(); i++) {
            centre += pose.x(i) / pose.parts();
            top = Math.min(top, pose.y(i) - Math.max(LABEL_ABOVE_CENTRE_PX, drawing.aboveCentre(pose, i) - LABEL_INTO_TOP_PX));
        }
        FontMetrics metrics = g.getFontMetrics();
        float x = (float) (camera.x(centre, zoom) - metrics.stringWidth(text) / 2.0);
        float y = (float) (camera.y(top, zoom) - metrics.getDescent());
        // A space's width clear on each side, so that two labels never read as one number.
        double pad = Math.max(3, metrics.stringWidth(" "));
        Rectangle2D box = new Rectangle2D.Double(x - pad, y - metrics.getAscent(), metrics.stringWidth(text) + 2 * pad,
                metrics.getHeight());
        for (Rectangle2D other : placed) {
            if (other.intersects(box)) {
                return;
            }
        }
        placed.add(box);
        g.setColor(colour);
        g.drawString(text, x, y);
    }

    /**
     * Which of a generation's other worms are labelled: the fittest few ({@link #LABELLED_OTHERS}),
     * one per group of identical worms (clones of one genome move alike, so they lie exactly on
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

    private static void paintWorld(Graphics2D g, Camera camera, double zoom, int width, Terrain terrain) {
        g.setStroke(new BasicStroke((float) Math.max(1, zoom)));
        double groundLeft = Math.max(Arena.GROUND_LEFT_PX, camera.leftPx() - 10);
        double groundRight = Math.min(Arena.GROUND_LEFT_PX + Arena.GROUND_LENGTH_PX,
                camera.leftPx() + width / zoom + 10);
        if (terrain.isFlat()) {
            box(g, camera, zoom, groundLeft, PixelScale.GROUND_TOP_PX, groundRight - groundLeft,
                    Arena.GROUND_HEIGHT_PX, GROUND_FILL, GROUND_OUTLINE);
        } else {
            TerrainPainter.paint(g, camera, zoom, groundLeft, groundRight, terrain, GROUND_FILL, GROUND_OUTLINE);
        }
        box(g, camera, zoom, Arena.WALL_X_PX - Arena.WALL_WIDTH_PX / 2, Arena.WALL_Y_PX - Arena.WALL_HEIGHT_PX / 2,
                Arena.WALL_WIDTH_PX, Arena.WALL_HEIGHT_PX, GROUND_FILL, GROUND_OUTLINE);
    }

    private static void box(Graphics2D g, Camera camera, double zoom, double leftPx, double topPx, double widthPx,
                            double heightPx, Color fill, Color outline) {
        if (widthPx <= 0) {
            return;
        }
        Rectangle2D.Double r = new Rectangle2D.Double(camera.x(leftPx, zoom), camera.y(topPx, zoom),
                widthPx * zoom, heightPx * zoom);
        g.setColor(fill);
        g.fill(r);
        g.setColor(outline);
        g.draw(r);
    }

    /**
     * The animal shown: its parts as one path of rotated boxes, filled then outlined, then its
     * joints (pins, or the muscles of those a muscle drives), then, on any body but the worm,
     * the dot on its tracked part. One path per colour rather than a shape per part: a few calls
     * per frame, not dozens. Parts touching the ground go in a second path with the contact fill
     * when {@code showContact}.
     */
    private static void paintAnimal(Graphics2D g, Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing,
                                    boolean showContact) {
        Pose pose = frame.pose();
        ReplayFrame.Effectors effectors = frame.effectors();
        Path2D.Double bodies = new Path2D.Double();
        Path2D.Double touching = new Path2D.Double();
        for (int i = 0; i < pose.parts(); i++) {
            appendPart(showContact && pose.touches(i) ? touching : bodies, camera, zoom, pose, drawing, i);
        }
        if (effectors.bristles()) {
            paintBristles(g, camera, zoom, pose, drawing, effectors.setae());
        }
        g.setStroke(new BasicStroke((float) Math.max(1, zoom)));
        g.setColor(WORM_FILL);
        g.fill(bodies);
        g.setColor(CONTACT_FILL);
        g.fill(touching);
        g.setColor(WORM_OUTLINE);
        g.draw(bodies);
        g.draw(touching);
        paintMuscles(g, camera, zoom, frame, drawing);
        paintJoints(g, camera, zoom, frame, drawing);
        if (!drawing.worm()) {
            int tracked = drawing.body().tracked();
            double radius = Math.max(1.5, TRACKED_MARK_RADIUS_PX * zoom);
            g.setColor(TRACKED_MARK);
            g.fill(new Ellipse2D.Double(camera.x(pose.x(tracked), zoom) - radius, camera.y(pose.y(tracked), zoom) - radius,
                    2 * radius, 2 * radius));
        }
    }

    /**
     * The two muscles of each joint a muscle drives, the top one from anchor to anchor on the
     * upper side of the gap (a worm's: along the segments' top edges) and the bottom one on the
     * lower side, as {@code creature.Muscle} anchors them. A muscle's colour and thickness show
     * how far it is contracted: pale and thin at its longest ({@link Muscle#MAX_LENGTH_PX}), red
     * and thick at its shortest ({@link Muscle#MIN_LENGTH_PX}).
     */
    private static void paintMuscles(Graphics2D g, Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing) {
        Pose pose = frame.pose();
        for (int j = 0; j < drawing.joints(); j++) {
            if (frame.driveOf(j) != JointKind.MUSCLE) {
                continue;
            }
            for (int side = -1; side <= 1; side += 2) {
                double[][] anchors = drawing.muscle(pose, j, side);
                double[] from = anchors[0];
                double[] to = anchors[1];
                double length = Math.hypot(to[0] - from[0], to[1] - from[1]);
                double contraction = Math.max(0, Math.min(1,
                        (Muscle.MAX_LENGTH_PX - length) / (Muscle.MAX_LENGTH_PX - Muscle.MIN_LENGTH_PX)));
                g.setColor(Palette.mix(MUSCLE_RELAXED, MUSCLE_CONTRACTED, contraction));
                g.setStroke(new BasicStroke((float) Math.max(1, zoom * (1 + 2.5 * contraction)),
                        BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.draw(new Line2D.Double(camera.x(from[0], zoom), camera.y(from[1], zoom),
                        camera.x(to[0], zoom), camera.y(to[1], zoom)));
            }
        }
    }

    /**
     * The bristles of every part touching the ground: short strokes under its bottom edge (the
     * edge at +y in its own frame, a worm segment's underside), one every
     * {@link #BRISTLE_SPACING_PX} along it, slanting towards its tail when sliding tail-wards is
     * the harder way ({@code setae} above 1, an earthworm's), towards its head when below 1;
     * longer the more the two frictions differ.
     */
    private static void paintBristles(Graphics2D g, Camera camera, double zoom, Pose pose, BodyDrawing drawing,
                                      double setae) {
        double slant = setae > 1 ? -1 : 1;
        double lengthPx = Math.min(6, 3 + Math.abs(Math.log10(setae)) * 1.5);
        Path2D.Double strokes = new Path2D.Double();
        for (int i = 0; i < pose.parts(); i++) {
            if (!pose.touches(i)) {
                continue;
            }
            double cos = Math.cos(pose.angle(i));
            double sin = Math.sin(pose.angle(i));
            double width = drawing.width(i);
            int bristles = Math.max(1, (int) Math.round(width / BRISTLE_SPACING_PX));
            for (int k = 0; k < bristles; k++) {
                double along = width * ((k + 0.5) / bristles - 0.5);
                double[] root = BodyDrawing.pointOn(pose, i, along, drawing.height(i) / 2);
                // Outwards from the bottom edge, leaning along the axis: 45 degrees.
                double tipX = root[0] + lengthPx * 0.7 * (slant * cos - sin);
                double tipY = root[1] + lengthPx * 0.7 * (slant * sin + cos);
                strokes.moveTo(camera.x(root[0], zoom), camera.y(root[1], zoom));
                strokes.lineTo(camera.x(tipX, zoom), camera.y(tipY, zoom));
            }
        }
        g.setColor(BRISTLE);
        g.setStroke(new BasicStroke((float) Math.max(1, zoom * 0.6), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(strokes);
    }

    /**
     * The other animals of a generation, each a plain silhouette of its parts and joint pins,
     * all in one path filled once: where two overlap they show as one. One fill of them all is
     * far cheaper than a fill and a stroke per animal, and antialiasing them is most of a frame's
     * drawing (docs/history/performance.md).
     */
    private static void paintCrowd(Graphics2D g, Camera camera, double zoom, List<ReplayFrame> others,
                                   BodyDrawing shown) {
        Path2D.Double crowd = new Path2D.Double();
        Path2D.Double edges = new Path2D.Double();
        double pinHalfWidth = Math.max(1, zoom) / 2;
        for (ReplayFrame other : others) {
            Pose pose = other.pose();
            BodyDrawing drawing = drawingOf(other, shown);
            for (int i = 0; i < pose.parts(); i++) {
                appendPart(crowd, camera, zoom, pose, drawing, i);
                appendPart(edges, camera, zoom, pose, drawing, i);
            }
            for (int j = 0; j < drawing.joints(); j++) {
                double[] endA = drawing.endA(pose, j);
                double[] point = drawing.point(pose, j);
                double[] endB = drawing.endB(pose, j);
                appendBar(crowd, camera.x(endA[0], zoom), camera.y(endA[1], zoom), camera.x(point[0], zoom),
                        camera.y(point[1], zoom), pinHalfWidth);
                appendBar(crowd, camera.x(point[0], zoom), camera.y(point[1], zoom), camera.x(endB[0], zoom),
                        camera.y(endB[1], zoom), pinHalfWidth);
            }
        }
        g.setColor(WORM_OUTLINE);
        g.fill(crowd);
        // The outlines opaque, each part's its own: where bodies overlap, each still shows its edges.
        Composite translucent = g.getComposite();
        g.setComposite(AlphaComposite.SrcOver);
        g.setColor(OTHERS_EDGE);
        g.setStroke(new BasicStroke((float) Math.max(1, zoom * 0.75)));
        g.draw(edges);
        g.setComposite(translucent);
    }

    /** Part {@code i} of {@code pose}, a box of its own size turned by its angle, as a closed outline on {@code path}, in screen pixels. */
    private static void appendPart(Path2D.Double path, Camera camera, double zoom, Pose pose, BodyDrawing drawing,
                                   int i) {
        // Both the original's angles and Java2D's turn with y pointing down: no mirroring here.
        double halfWidth = drawing.width(i) / 2 * zoom;
        double halfHeight = drawing.height(i) / 2 * zoom;
        double cos = Math.cos(pose.angle(i));
        double sin = Math.sin(pose.angle(i));
        double cx = camera.x(pose.x(i), zoom);
        double cy = camera.y(pose.y(i), zoom);
        double ux = cos * halfWidth;
        double uy = sin * halfWidth;
        double vx = -sin * halfHeight;
        double vy = cos * halfHeight;
        path.moveTo(cx - ux - vx, cy - uy - vy);
        path.lineTo(cx + ux - vx, cy + uy - vy);
        path.lineTo(cx + ux + vx, cy + uy + vy);
        path.lineTo(cx - ux + vx, cy - uy + vy);
        path.closePath();
    }

    /** A straight bar from (x0, y0) to (x1, y1), {@code halfWidth} to each side, as a closed outline on {@code path}. */
    private static void appendBar(Path2D.Double path, double x0, double y0, double x1, double y1, double halfWidth) {
        double length = Math.hypot(x1 - x0, y1 - y0);
        if (length < 1e-9) {
            return;
        }
        double nx = -(y1 - y0) / length * halfWidth;
        double ny = (x1 - x0) / length * halfWidth;
        path.moveTo(x0 + nx, y0 + ny);
        path.lineTo(x1 + nx, y1 + ny);
        path.lineTo(x1 - nx, y1 - ny);
        path.lineTo(x0 - nx, y0 - ny);
        path.closePath();
    }

    /**
     * The pins of every joint no muscle drives: from the end of part A to the joint's point and
     * on to the end of part B, with a ring at the point.
     */
    private static void paintJoints(Graphics2D g, Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing) {
        Pose pose = frame.pose();
        double radius = Math.max(1.5, JOINT_RADIUS_PX * zoom);
        Path2D.Double pins = new Path2D.Double();
        Path2D.Double rings = new Path2D.Double();
        boolean any = false;
        for (int j = 0; j < drawing.joints(); j++) {
            if (frame.driveOf(j) == JointKind.MUSCLE) {
                continue;
            }
            any = true;
            double[] endA = drawing.endA(pose, j);
            double[] point = drawing.point(pose, j);
            double[] endB = drawing.endB(pose, j);
            double jx = camera.x(point[0], zoom);
            double jy = camera.y(point[1], zoom);
            pins.moveTo(camera.x(endA[0], zoom), camera.y(endA[1], zoom));
            pins.lineTo(jx, jy);
            pins.lineTo(camera.x(endB[0], zoom), camera.y(endB[1], zoom));
            rings.append(new Ellipse2D.Double(jx - radius, jy - radius, 2 * radius, 2 * radius), false);
        }
        if (!any) {
            return;
        }
        g.setStroke(new BasicStroke((float) Math.max(1, zoom), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(JOINT);
        g.draw(pins);
        g.setColor(WORM_FILL);
        g.fill(rings);
        g.setColor(JOINT);
        g.draw(rings);
    }

    private static void paintScale(Graphics2D g, Camera camera, double zoom, int width, int height,
                                   ReplayFrame frame) {
        Font font = labelFont(height);
        g.setFont(font);
        FontMetrics metrics = g.getFontMetrics();
        g.setStroke(new BasicStroke(1f));
        Terrain terrain = frame.effectors().habitat().terrain();
        double start = frame.startXPx();
        long first = (long) Math.floor((camera.leftPx() - start) / TICK_PX);
        long last = (long) Math.ceil((camera.leftPx() + width / zoom - start) / TICK_PX);
        for (long k = first; k <= last; k++) {
            long distance = k * TICK_PX;
            double x = camera.x(start + distance, zoom);
            double groundY = camera.y(terrain.groundYPx(start + distance), zoom);
            boolean labelled = distance % LABEL_PX == 0;
            double tick = (labelled ? 8 : 4) * zoom;
            g.setColor(distance == 0 ? WORM_OUTLINE : SCALE);
            g.draw(new Line2D.Double(x, groundY, x, groundY + tick));
            String label = Long.toString(distance);
            double labelLeft = x - metrics.stringWidth(label) / 2.0;
            // A label the view's edge would cut is left out: "100" cut to "00" misleads.
            if (labelled && labelLeft >= 0 && labelLeft + metrics.stringWidth(label) <= width) {
                g.drawString(label, (float) labelLeft, (float) (groundY + tick + metrics.getAscent() + 1));
            }
        }
        double metrePx = 1.0 / frame.metresPerPixel();
        float barY = height - metrics.getDescent() - 4;
        float barX = 8;
        g.setColor(SCALE);
        g.draw(new Line2D.Double(barX, barY, barX + metrePx * zoom, barY));
        g.draw(new Line2D.Double(barX, barY - 3, barX, barY + 3));
        g.draw(new Line2D.Double(barX + metrePx * zoom, barY - 3, barX + metrePx * zoom, barY + 3));
        g.drawString("1 m", (float) (barX + metrePx * zoom + 5), barY + metrics.getAscent() / 2f - 1);
    }

    private static void paintText(Graphics2D g, int width, int height, ReplayFrame frame) {
        Font big = labelFont(height).deriveFont(Font.BOLD, Math.max(11f, height / 14f));
        Font small = labelFont(height);
        String fitness = frame.failed() ? "simulation broke" : "fitness " + format(frame.fitness());
        String steps = "step " + frame.step() + " / " + frame.lifespan();
        String record = recordLine(frame);
        int margin = Math.max(6, height / 40);
        g.setColor(TEXT);
        g.setFont(big);
        FontMetrics bigMetrics = g.getFontMetrics();
        float y = margin + bigMetrics.getAscent();
        g.drawString(fitness, width - margin - bigMetrics.stringWidth(fitness), y);
        g.setFont(small);
        FontMetrics smallMetrics = g.getFontMetrics();
        y += smallMetrics.getHeight();
        g.drawString(steps, width - margin - smallMetrics.stringWidth(steps), y);
        if (record != null) {
            y += smallMetrics.getHeight();
            g.drawString(record, width - margin - smallMetrics.stringWidth(record), y);
        }
        if (frame.caption() != null && !frame.caption().isEmpty()) {
            g.drawString(frame.caption(), margin, margin + smallMetrics.getAscent());
        }
    }

    /** At the end of a replay: the recorded fitness and whether the replay reproduced it. */
    private static String recordLine(ReplayFrame frame) {
        if (!frame.finished() || Double.isNaN(frame.recordedFitness())) {
            return Double.isNaN(frame.recordedFitness()) ? null : "recorded " + formatRecorded(frame.recordedFitness());
        }
        return "recorded " + formatRecorded(frame.recordedFitness())
                + (frame.matchesRecord() ? ": exact match" : ": differs");
    }

    private static String formatRecorded(double fitness) {
        return fitness == Score.FAILED_FITNESS ? "failed" : format(fitness);
    }

    static String format(double fitness) {
        return String.format(Locale.ROOT, "%.2f", fitness);
    }

    private static Font labelFont(int height) {
        int size = Math.round(Math.max(9f, height / 22f));
        Font[] fonts = LABEL_FONTS;
        if (size < fonts.length) {
            return fonts[size];
        }
        return new Font(Font.SANS_SERIF, Font.PLAIN, size);
    }

    /** The label fonts of the usual sizes, made once: fonts are immutable, and a frame asks for several. */
    private static final Font[] LABEL_FONTS = new Font[64];

    static {
        for (int size = 0; size < LABEL_FONTS.length; size++) {
            LABEL_FONTS[size] = new Font(Font.SANS_SERIF, Font.PLAIN, size);
        }
    }
}
