package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Muscle;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.ReplayFrame;

/** Draws the muscles of the joints a muscle drives, coloured by how far each is contracted. Stateless and thread-safe. */
final class MusclePainter {
    private MusclePainter() {
    }

    /**
     * The two muscles of each joint a muscle drives, the top one from anchor to anchor on the
     * upper side of the gap (a worm's: along the segments' top edges) and the bottom one on the
     * lower side, as {@code creature.Muscle} anchors them. A muscle's colour and thickness show
     * how far it is contracted: pale and thin at its longest ({@link Muscle#MAX_LENGTH_PX}), red
     * and thick at its shortest ({@link Muscle#MIN_LENGTH_PX}).
     */
    static void paint(Graphics2D g, WorldPainter.Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing) {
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
                g.setColor(Palette.mix(WorldPainter.MUSCLE_RELAXED, WorldPainter.MUSCLE_CONTRACTED, contraction));
                g.setStroke(new BasicStroke((float) Math.max(1, zoom * (1 + 2.5 * contraction)),
                        BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.draw(new Line2D.Double(camera.x(from[0], zoom), camera.y(from[1], zoom),
                        camera.x(to[0], zoom), camera.y(to[1], zoom)));
            }
        }
    }
}
