package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Arc2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.Gait;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * Debug drawing over the world view, as the jbox2d testbed draws it: the tracked part's path so
 * far, each part's centre of mass (a cross; a ring at the whole body's), each joint's anchors
 * (its point as each of its two parts carries it) and, for a drive with angle limits, the range
 * part B may turn through from part A, and the contact points: the parts' corners within {@link
 * Gait#CLEARANCE_PX} of the ground. Drawn over {@link WorldPainter}'s picture, through the same
 * view. Needs no display. Stateless and thread-safe.
 */
public final class DebugOverlay {
    public static final Color PATH = new Color(250, 230, 120);
    public static final Color CENTRE = new Color(230, 110, 230);
    public static final Color ANCHOR = new Color(90, 210, 230);
    public static final Color CONTACT = new Color(240, 70, 60);
    /** The colours it draws in, for a GIF's palette. */
    static final Color[] COLOURS = {PATH, CENTRE, ANCHOR, CONTACT};

    private DebugOverlay() {
    }

    /**
     * Draws the overlay for {@code frame} over a {@code width} x {@code height} picture that
     * {@code painter} painted with the pan given; {@code path} holds the tracked part's centre,
     * x then y in original pixels, step by step so far (may be empty).
     */
    public static void paint(Graphics2D g, WorldPainter painter, int width, int height, ReplayFrame frame,
                             double panXPx, double panYPx, double[] path) {
        if (frame == null || height <= 0) {
            return;
        }
        double zoom = height / painter.viewHeightPx();
        BodyDrawing drawing = BodyDrawing.of(frame.body());
        WorldPainter.Camera camera = WorldPicking.camera(painter, width, height, frame, drawing, panXPx, panYPx);
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            float line = (float) Math.max(1, zoom * 0.8);
            g2.setStroke(new BasicStroke(line));
            if (path.length >= 4) {
                Path2D.Double trail = new Path2D.Double();
                trail.moveTo(camera.x(path[0], zoom), camera.y(path[1], zoom));
                for (int k = 2; k + 1 < path.length; k += 2) {
                    trail.lineTo(camera.x(path[k], zoom), camera.y(path[k + 1], zoom));
                }
                g2.setColor(PATH);
                g2.draw(trail);
            }
            Pose pose = frame.pose();
            BodyDefinition body = frame.body();
            double r = Math.max(2.5, 3 * zoom);
            double massX = 0;
            double massY = 0;
            double mass = 0;
            g2.setColor(CENTRE);
            for (int i = 0; i < pose.parts(); i++) {
                double x = camera.x(pose.x(i), zoom);
                double y = camera.y(pose.y(i), zoom);
                g2.draw(new Line2D.Double(x - r, y, x + r, y));
                g2.draw(new Line2D.Double(x, y - r, x, y + r));
                double m = drawing.width(i) * drawing.height(i);
                massX += pose.x(i) * m;
                massY += pose.y(i) * m;
                mass += m;
            }
            g2.draw(new Ellipse2D.Double(camera.x(massX / mass, zoom) - 2 * r, camera.y(massY / mass, zoom) - 2 * r,
                    4 * r, 4 * r));
            for (int j = 0; j < drawing.joints(); j++) {
                double[] inA = drawing.point(pose, j);
                double[] endA = drawing.endA(pose, j);
                double[] endB = drawing.endB(pose, j);
                g2.setColor(ANCHOR);
                for (double[] p : new double[][] {inA, endA, endB}) {
                    g2.draw(new Rectangle2D.Double(camera.x(p[0], zoom) - r / 1.5, camera.y(p[1], zoom) - r / 1.5,
                            2 * r / 1.5, 2 * r / 1.5));
                }
                BodyDefinition.Joint joint = body.joint(j);
                if (joint.limits().isPresent()) {
                    double reach = 14 * zoom;
                    double baseAngle = pose.angle(joint.partA());
                    double lower = baseAngle + joint.limits().get().lower();
                    double upper = baseAngle + joint.limits().get().upper();
                    double cx = camera.x(inA[0], zoom);
                    double cy = camera.y(inA[1], zoom);
                    // Screen angles turn with y down, as the original's do; Arc2D's turn the other way.
                    g2.draw(new Arc2D.Double(cx - reach, cy - reach, 2 * reach, 2 * reach, -Math.toDegrees(upper),
                            Math.toDegrees(upper - lower), Arc2D.PIE));
                }
            }
            g2.setColor(CONTACT);
            for (int i = 0; i < pose.parts(); i++) {
                double cos = Math.cos(pose.angle(i));
                double sin = Math.sin(pose.angle(i));
                double hw = drawing.width(i) / 2;
                double hh = drawing.height(i) / 2;
                for (int corner = 0; corner < 4; corner++) {
                    double u = (corner == 0 || corner == 3) ? -hw : hw;
                    double v = corner < 2 ? -hh : hh;
                    double x = pose.x(i) + u * cos - v * sin;
                    double y = pose.y(i) + u * sin + v * cos;
                    if (y >= PixelScale.GROUND_TOP_PX - Gait.CLEARANCE_PX) {
                        g2.fill(new Ellipse2D.Double(camera.x(x, zoom) - r, camera.y(y, zoom) - r, 2 * r, 2 * r));
                    }
                }
            }
        } finally {
            g2.dispose();
        }
    }
}
