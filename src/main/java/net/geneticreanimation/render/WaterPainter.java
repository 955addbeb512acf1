package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;

/**
 * Draws the water a world is filled with: the whole view tinted, with faint level lines every
 * {@value #LINE_SPACING_PX} px of depth that move with the world, so a swimmer's travel shows
 * against them as against the ground. Stateless and thread-safe.
 */
final class WaterPainter {
    /** The water: the background's dark blue. */
    static final Color WATER = new Color(18, 36, 58);
    static final Color LINES = new Color(30, 56, 84);
    private static final double LINE_SPACING_PX = 40;
    private static final double DASH_PX = 24;

    private WaterPainter() {
    }

    static void paint(Graphics2D g, WorldPainter.Camera camera, double zoom, int width, int height) {
        g.setColor(WATER);
        g.fillRect(0, 0, width, height);
        g.setColor(LINES);
        g.setStroke(new BasicStroke((float) Math.max(1, zoom)));
        double leftPx = camera.leftPx();
        double rightPx = leftPx + width / zoom;
        double topPx = camera.topPx();
        double bottomPx = topPx + height / zoom;
        for (double y = Math.ceil(topPx / LINE_SPACING_PX) * LINE_SPACING_PX; y < bottomPx; y += LINE_SPACING_PX) {
            for (double x = Math.floor(leftPx / (2 * DASH_PX)) * 2 * DASH_PX; x < rightPx; x += 2 * DASH_PX) {
                g.draw(new Line2D.Double(camera.x(x, zoom), camera.y(y, zoom), camera.x(x + DASH_PX, zoom),
                        camera.y(y, zoom)));
            }
        }
    }
}
