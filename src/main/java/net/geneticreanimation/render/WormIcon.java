package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Point2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;

/**
 * The program's icon, drawn here rather than kept as an opaque file: the worm of five segments
 * in mid-stride on the ground, its head raised, in the colours the world is drawn with. The committed
 * PNGs under {@code packaging/icons} are these pictures ({@code IconFiles} writes them, and a
 * test keeps the two equal). Smaller sizes leave out the details that would turn to noise.
 *
 * <p>Thread-safe: it holds no state.
 */
public final class WormIcon {
    /** The sizes desktops ask for: menus and title bars (16 to 48), launchers and docks (64 to 256). */
    public static final List<Integer> SIZES = List.of(16, 32, 48, 64, 128, 256);

    private WormIcon() {
    }

    /** The icon at {@code size} x {@code size} pixels, with a transparent outside. */
    public static BufferedImage draw(int size) {
        if (size < 16) {
            throw new IllegalArgumentException("an icon of " + size + " px is too small to draw; at least 16");
        }
        BufferedImage image = new BufferedImage(size, size, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            g.scale(size, size);
            paint(g, size);
        } finally {
            g.dispose();
        }
        return image;
    }

    /** The icon at every size of {@link #SIZES}, smallest first: what a window gives its title bar and task bar. */
    public static List<BufferedImage> all() {
        return SIZES.stream().map(WormIcon::draw).toList();
    }

    /** The icon as a PNG file's bytes. */
    public static byte[] png(int size) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try {
            ImageIO.write(draw(size), "png", bytes);
        } catch (IOException e) {
            throw new UncheckedIOException("writing a PNG into memory failed", e);
        }
        return bytes.toByteArray();
    }

    /** Paints in a unit square; {@code pixels} is the size it ends up, to choose the detail. */
    private static void paint(Graphics2D g, int pixels) {
        double onePixel = 1.0 / pixels;
        g.setColor(Palette.BACKGROUND);
        g.fill(new RoundRectangle2D.Double(0, 0, 1, 1, 0.28, 0.28));

        double groundY = 0.82;
        g.setColor(WorldPainter.GROUND_OUTLINE);
        g.fill(new RoundRectangle2D.Double(0.08, groundY, 0.84, Math.max(0.045, 1.5 * onePixel), 0.05, 0.05));

        List<Point2D> joints = body();
        double thickness = pixels < 32 ? 0.2 : 0.16;
        double outline = Math.max(0.04, 1.2 * onePixel);
        // Segment by segment, tail first, each with a dark rim: where one overlaps the one
        // before, the rim shows them as separate parts, as the world view draws them. Below
        // 32 px the rims would eat the body, so it is drawn whole.
        boolean separate = pixels >= 32;
        for (int i = 0; i + 1 < joints.size(); i++) {
            segment(g, joints.get(i), joints.get(i + 1), thickness + outline, Palette.BACKGROUND);
            if (separate) {
                segment(g, joints.get(i), joints.get(i + 1), thickness, WorldPainter.WORM_OUTLINE);
            }
        }
        for (int i = 0; !separate && i + 1 < joints.size(); i++) {
            segment(g, joints.get(i), joints.get(i + 1), thickness, WorldPainter.WORM_OUTLINE);
        }
        Point2D head = joints.get(joints.size() - 1);
        double headR = thickness * 0.78;
        disc(g, head, headR + outline / 2, Palette.BACKGROUND);
        disc(g, head, headR, WorldPainter.WORM_OUTLINE);
        if (pixels >= 32) {
            for (Point2D joint : joints.subList(1, joints.size() - 1)) {
                disc(g, joint, thickness * 0.2, WorldPainter.JOINT);
            }
        }
        // The eye, looking ahead: a white with a pupil when there are pixels enough, else a dot.
        Point2D eye = new Point2D.Double(head.getX() + headR * 0.30, head.getY() - headR * 0.25);
        if (pixels >= 32) {
            disc(g, eye, headR * 0.42, WorldPainter.TEXT);
            disc(g, new Point2D.Double(eye.getX() + headR * 0.14, eye.getY()), headR * 0.22, Palette.BACKGROUND);
        } else {
            disc(g, eye, Math.max(headR * 0.3, 0.8 * onePixel), Palette.BACKGROUND);
        }
    }

    /** The six joints (ends included) of the five segments: the tail on the ground, a hump, the head raised. */
    private static List<Point2D> body() {
        double[][] points = {{0.13, 0.70}, {0.29, 0.70}, {0.40, 0.52}, {0.55, 0.44}, {0.66, 0.58}, {0.80, 0.42}};
        List<Point2D> joints = new ArrayList<>();
        for (double[] point : points) {
            joints.add(new Point2D.Double(point[0], point[1]));
        }
        return joints;
    }

    private static void disc(Graphics2D g, Point2D centre, double radius, Color colour) {
        g.setColor(colour);
        g.fill(new Ellipse2D.Double(centre.getX() - radius, centre.getY() - radius, 2 * radius, 2 * radius));
    }

    /** One segment: a line with round ends from joint {@code a} to joint {@code b}. */
    private static void segment(Graphics2D g, Point2D a, Point2D b, double width, Color colour) {
        g.setColor(colour);
        g.setStroke(new BasicStroke((float) width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(new Line2D.Double(a, b));
    }
}
