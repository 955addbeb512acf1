package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.Task;

/**
 * Draws what a task asks of the animal, behind it: the follow task's target (a light on a
 * post standing on the ground where the target is) and the jump task's height mark (a dashed
 * line at the highest the animal's lowest part centre has been above the ground beneath it, the
 * fitness so far, labelled). Other tasks have no mark, so their pictures are as before.
 * Stateless and thread-safe.
 */
final class TaskMarkPainter {
    /** The target and the jump mark: the highlight's yellow. */
    static final Color MARK = WorldPainter.HIGHLIGHT;
    /** The target's post, px above the ground, and its light's radius. */
    static final double POST_PX = 60;
    static final double LIGHT_RADIUS_PX = 6;
    /** The jump mark reaches this far to each side of the animal's centre, px. */
    static final double JUMP_MARK_HALF_WIDTH_PX = 50;

    private TaskMarkPainter() {
    }

    static void paint(Graphics2D g, WorldPainter.Camera camera, double zoom, ReplayFrame frame, int height) {
        Terrain terrain = frame.effectors().habitat().terrain();
        if (!Double.isNaN(frame.targetXPx())) {
            double x = camera.x(frame.targetXPx(), zoom);
            double ground = camera.y(terrain.groundYPx(frame.targetXPx()), zoom);
            double top = ground - POST_PX * zoom;
            double radius = Math.max(3, LIGHT_RADIUS_PX * zoom);
            g.setColor(MARK);
            g.setStroke(new BasicStroke((float) Math.max(1, zoom), BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10,
                    new float[] {(float) (4 * zoom), (float) (3 * zoom)}, 0));
            g.draw(new Line2D.Double(x, ground, x, top));
            g.fill(new Ellipse2D.Double(x - radius, top - radius, 2 * radius, 2 * radius));
        }
        if (frame.effectors().task() == Task.JUMP && !frame.failed() && frame.fitness() > 0) {
            Pose pose = frame.pose();
            double centre = 0;
            for (int i = 0; i < pose.parts(); i++) {
                centre += pose.x(i) / pose.parts();
            }
            double y = camera.y(terrain.groundYPx(centre) - frame.fitness(), zoom);
            double left = camera.x(centre - JUMP_MARK_HALF_WIDTH_PX, zoom);
            double right = camera.x(centre + JUMP_MARK_HALF_WIDTH_PX, zoom);
            g.setColor(MARK);
            g.setStroke(new BasicStroke((float) Math.max(1, zoom), BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10,
                    new float[] {(float) (5 * zoom), (float) (4 * zoom)}, 0));
            g.draw(new Line2D.Double(left, y, right, y));
            g.setFont(LabelPainter.labelFont(height));
            FontMetrics metrics = g.getFontMetrics();
            g.drawString("highest " + Math.round(frame.fitness()) + " px", (float) (right + 4),
                    (float) (y + metrics.getAscent() / 2.0 - 1));
        }
    }
}
