package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import net.geneticreanimation.creature.Pose;

/** Draws the bristles under the parts touching the ground, slanted by the setae ratio. Stateless and thread-safe. */
final class BristlePainter {
    /** A bristle every 5 px of a part's bottom edge: a worm's segment has four. */
    private static final double BRISTLE_SPACING_PX = 5;

    private BristlePainter() {
    }

    /**
     * The bristles of every part touching the ground: short strokes under its bottom edge (the
     * edge at +y in its own frame, a worm segment's underside), one every
     * {@link #BRISTLE_SPACING_PX} along it, slanting towards its tail when sliding tail-wards is
     * the harder way ({@code setae} above 1, an earthworm's), towards its head when below 1;
     * longer the more the two frictions differ.
     */
    static void paint(Graphics2D g, WorldPainter.Camera camera, double zoom, Pose pose, BodyDrawing drawing,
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
        g.setColor(WorldPainter.BRISTLE);
        g.setStroke(new BasicStroke((float) Math.max(1, zoom * 0.6), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(strokes);
    }
}
