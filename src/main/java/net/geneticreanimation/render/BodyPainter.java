package net.geneticreanimation.render;

import java.awt.AlphaComposite;
import java.awt.BasicStroke;
import java.awt.Composite;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.util.List;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * Draws the animals of a world: the one shown (its parts, its joints' pins, its muscles and
 * bristles through {@link MusclePainter} and {@link BristlePainter}, the dot on its tracked part)
 * and a generation's others as one translucent crowd. Stateless and thread-safe.
 */
final class BodyPainter {
    private BodyPainter() {
    }

    /**
     * The animal shown: its parts as one path of rotated boxes, filled then outlined, then its
     * joints (pins, or the muscles of those a muscle drives), then, on any body but the worm,
     * the dot on its tracked part. One path per colour rather than a shape per part: a few calls
     * per frame, not dozens. Parts touching the ground go in a second path with the contact fill
     * when {@code showContact}.
     */
    static void paint(Graphics2D g, WorldPainter.Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing,
                                    boolean showContact) {
        Pose pose = frame.pose();
        ReplayFrame.Effectors effectors = frame.effectors();
        Path2D.Double bodies = new Path2D.Double();
        Path2D.Double touching = new Path2D.Double();
        for (int i = 0; i < pose.parts(); i++) {
            appendPart(showContact && pose.touches(i) ? touching : bodies, camera, zoom, pose, drawing, i);
        }
        if (effectors.bristles()) {
            BristlePainter.paint(g, camera, zoom, pose, drawing, effectors.setae());
        }
        g.setStroke(new BasicStroke((float) Math.max(1, zoom)));
        g.setColor(WorldPainter.WORM_FILL);
        g.fill(bodies);
        g.setColor(WorldPainter.CONTACT_FILL);
        g.fill(touching);
        g.setColor(WorldPainter.WORM_OUTLINE);
        g.draw(bodies);
        g.draw(touching);
        MusclePainter.paint(g, camera, zoom, frame, drawing);
        paintJoints(g, camera, zoom, frame, drawing);
        if (!drawing.worm()) {
            int tracked = drawing.body().tracked();
            double radius = Math.max(1.5, WorldPainter.TRACKED_MARK_RADIUS_PX * zoom);
            g.setColor(WorldPainter.TRACKED_MARK);
            g.fill(new Ellipse2D.Double(camera.x(pose.x(tracked), zoom) - radius, camera.y(pose.y(tracked), zoom) - radius,
                    2 * radius, 2 * radius));
        }
    }

    /**
     * The pins of every joint no muscle drives: from the end of part A to the joint's point and
     * on to the end of part B, with a ring at the point.
     */
    static void paintJoints(Graphics2D g, WorldPainter.Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing) {
        Pose pose = frame.pose();
        double radius = Math.max(1.5, WorldPainter.JOINT_RADIUS_PX * zoom);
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
        g.setColor(WorldPainter.JOINT);
        g.draw(pins);
        g.setColor(WorldPainter.WORM_FILL);
        g.fill(rings);
        g.setColor(WorldPainter.JOINT);
        g.draw(rings);
    }

    /**
     * The other animals of a generation, each a plain silhouette of its parts and joint pins,
     * all in one path filled once: where two overlap they show as one. One fill of them all is
     * far cheaper than a fill and a stroke per animal, and antialiasing them is most of a frame's
     * drawing (docs/history/performance.md).
     */
    static void paintCrowd(Graphics2D g, WorldPainter.Camera camera, double zoom, List<ReplayFrame> others,
                                   BodyDrawing shown) {
        Path2D.Double crowd = new Path2D.Double();
        Path2D.Double edges = new Path2D.Double();
        double pinHalfWidth = Math.max(1, zoom) / 2;
        for (ReplayFrame other : others) {
            Pose pose = other.pose();
            BodyDrawing drawing = WorldPainter.drawingOf(other, shown);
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
        g.setColor(WorldPainter.WORM_OUTLINE);
        g.fill(crowd);
        // The outlines opaque, each part's its own: where bodies overlap, each still shows its edges.
        Composite translucent = g.getComposite();
        g.setComposite(AlphaComposite.SrcOver);
        g.setColor(WorldPainter.OTHERS_EDGE);
        g.setStroke(new BasicStroke((float) Math.max(1, zoom * 0.75)));
        g.draw(edges);
        g.setComposite(translucent);
    }

    /** Part {@code i} of {@code pose}, a box of its own size turned by its angle, as a closed outline on {@code path}, in screen pixels. */
    static void appendPart(Path2D.Double path, WorldPainter.Camera camera, double zoom, Pose pose, BodyDrawing drawing,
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
    static void appendBar(Path2D.Double path, double x0, double y0, double x1, double y1, double halfWidth) {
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
}
