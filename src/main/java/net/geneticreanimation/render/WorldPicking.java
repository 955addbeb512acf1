package net.geneticreanimation.render;

import java.util.List;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * Which animal a point of the world view shows, as {@link WorldPainter} draws it: the view
 * following the shown frame's animal, zoomed to the view's height, moved by the user's pan.
 * Stateless and thread-safe.
 */
public final class WorldPicking {
    /** How far from a part's edge a click still picks it, in screen pixels. */
    private static final double SLACK_PX = 3;

    private WorldPicking() {
    }

    /**
     * The index in {@code others} of the animal one of whose parts lies under the point
     * ({@code x}, {@code y}) of a {@code width} x {@code height} view painted by {@code painter}
     * as {@link WorldPainter#paint(java.awt.Graphics2D, int, int, ReplayFrame, List, double, double)}
     * paints it; -1 if none (or the shown animal is on top there).
     */
    public static int otherAt(WorldPainter painter, int width, int height, ReplayFrame frame, List<ReplayFrame> others,
                              double panXPx, double panYPx, double x, double y) {
        if (frame == null || others.isEmpty() || height <= 0) {
            return -1;
        }
        double zoom = height / painter.viewHeightPx();
        BodyDrawing drawing = BodyDrawing.of(frame.body());
        WorldPainter.Camera camera = camera(painter, width, height, frame, drawing, panXPx, panYPx);
        // Back into the world's pixels.
        double wx = camera.leftPx() + x / zoom;
        double wy = camera.topPx() + y / zoom;
        double slack = SLACK_PX / zoom;
        if (covers(frame, drawing, wx, wy, slack)) {
            return -1;
        }
        for (int k = others.size() - 1; k >= 0; k--) {
            ReplayFrame other = others.get(k);
            BodyDrawing own = other.body().equals(frame.body()) ? drawing : BodyDrawing.of(other.body());
            if (covers(other, own, wx, wy, slack)) {
                return k;
            }
        }
        return -1;
    }

    /** The view {@code painter} paints {@code frame} through, moved by the pan. */
    static WorldPainter.Camera camera(WorldPainter painter, int width, int height, ReplayFrame frame,
                                      BodyDrawing drawing, double panXPx, double panYPx) {
        double zoom = height / painter.viewHeightPx();
        WorldPainter.Camera following = WorldPainter.Camera.following(frame.pose(), drawing, width / zoom,
                painter.viewHeightPx());
        return new WorldPainter.Camera(following.leftPx() + panXPx, following.topPx() + panYPx);
    }

    private static boolean covers(ReplayFrame frame, BodyDrawing drawing, double wx, double wy, double slack) {
        Pose pose = frame.pose();
        for (int i = 0; i < pose.parts(); i++) {
            double dx = wx - pose.x(i);
            double dy = wy - pose.y(i);
            double cos = Math.cos(pose.angle(i));
            double sin = Math.sin(pose.angle(i));
            double along = dx * cos + dy * sin;
            double across = -dx * sin + dy * cos;
            if (Math.abs(along) <= drawing.width(i) / 2 + slack && Math.abs(across) <= drawing.height(i) / 2 + slack) {
                return true;
            }
        }
        return false;
    }
}
