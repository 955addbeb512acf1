package net.geneticreanimation.render;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import net.geneticreanimation.creature.Terrain;

/**
 * Draws a terrain's ground: its profile from the view's left edge to its right, filled down to
 * the ground's bottom and outlined along its top. Stateless and thread-safe.
 */
final class TerrainPainter {
    private TerrainPainter() {
    }

    static void paint(Graphics2D g, WorldPainter.Camera camera, double zoom, double leftPx, double rightPx,
                      Terrain terrain, Color fill, Color outline) {
        double bottom = terrain.lowestYPx() + Terrain.THICKNESS_PX;
        Path2D.Double top = new Path2D.Double();
        top.moveTo(camera.x(leftPx, zoom), camera.y(terrain.groundYPx(leftPx), zoom));
        for (int i = 0; i < terrain.profilePoints(); i++) {
            double x = terrain.profileX(i);
            if (x > leftPx && x < rightPx) {
                top.lineTo(camera.x(x, zoom), camera.y(terrain.profileY(i), zoom));
            } else if (x >= rightPx) {
                break;
            }
        }
        top.lineTo(camera.x(rightPx, zoom), camera.y(terrain.groundYPx(rightPx), zoom));
        Path2D.Double ground = new Path2D.Double(top);
        ground.lineTo(camera.x(rightPx, zoom), camera.y(bottom, zoom));
        ground.lineTo(camera.x(leftPx, zoom), camera.y(bottom, zoom));
        ground.closePath();
        g.setColor(fill);
        g.fill(ground);
        g.setColor(outline);
        g.draw(top);
    }
}
