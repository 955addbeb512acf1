package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.sim.Arena;

/**
 * Draws the ground and the wall; a terrain's ground as its profile from the view's left edge to its right, filled down to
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

    /** The ground in view, flat (one box, the original's) or shaped, and the wall. */
    static void paintGround(Graphics2D g, WorldPainter.Camera camera, double zoom, int width, Terrain terrain) {
        g.setStroke(new BasicStroke((float) Math.max(1, zoom)));
        double groundLeft = Math.max(Arena.GROUND_LEFT_PX, camera.leftPx() - 10);
        double groundRight = Math.min(Arena.GROUND_LEFT_PX + Arena.GROUND_LENGTH_PX,
                camera.leftPx() + width / zoom + 10);
        if (terrain.isFlat()) {
            box(g, camera, zoom, groundLeft, PixelScale.GROUND_TOP_PX, groundRight - groundLeft,
                    Arena.GROUND_HEIGHT_PX, WorldPainter.GROUND_FILL, WorldPainter.GROUND_OUTLINE);
        } else {
            paint(g, camera, zoom, groundLeft, groundRight, terrain, WorldPainter.GROUND_FILL, WorldPainter.GROUND_OUTLINE);
        }
        box(g, camera, zoom, Arena.WALL_X_PX - Arena.WALL_WIDTH_PX / 2, Arena.WALL_Y_PX - Arena.WALL_HEIGHT_PX / 2,
                Arena.WALL_WIDTH_PX, Arena.WALL_HEIGHT_PX, WorldPainter.GROUND_FILL, WorldPainter.GROUND_OUTLINE);
    }

    static void box(Graphics2D g, WorldPainter.Camera camera, double zoom, double leftPx, double topPx, double widthPx,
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
}
