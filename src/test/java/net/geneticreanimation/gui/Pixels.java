package net.geneticreanimation.gui;

import java.awt.Color;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.ArrayDeque;

/** Counting pixels of a colour in a picture, for rendering tests. */
public final class Pixels {
    private Pixels() {
    }

    /** Pixels in {@code area} within {@code tolerance} of {@code colour} on every channel. */
    public static int count(BufferedImage image, Rectangle area, Color colour, int tolerance) {
        int count = 0;
        Rectangle clipped = area.intersection(new Rectangle(0, 0, image.getWidth(), image.getHeight()));
        for (int y = clipped.y; y < clipped.y + clipped.height; y++) {
            for (int x = clipped.x; x < clipped.x + clipped.width; x++) {
                if (near(image.getRGB(x, y), colour, tolerance)) {
                    count++;
                }
            }
        }
        return count;
    }

    public static int count(BufferedImage image, Color colour, int tolerance) {
        return count(image, new Rectangle(0, 0, image.getWidth(), image.getHeight()), colour, tolerance);
    }

    public static boolean near(int rgb, Color colour, int tolerance) {
        Color c = new Color(rgb);
        return Math.abs(c.getRed() - colour.getRed()) <= tolerance
                && Math.abs(c.getGreen() - colour.getGreen()) <= tolerance
                && Math.abs(c.getBlue() - colour.getBlue()) <= tolerance;
    }

    /**
     * How many separate solid blocks of {@code colour} (at least {@code size} x {@code size}
     * pixels, exact colour) {@code area} holds: a chart's point markers, not its thinner lines.
     */
    public static int solidBlocks(BufferedImage image, Rectangle area, Color colour, int size) {
        int width = image.getWidth();
        int height = image.getHeight();
        boolean[][] corner = new boolean[height][width];
        for (int y = area.y; y + size <= Math.min(height, area.y + area.height); y++) {
            for (int x = area.x; x + size <= Math.min(width, area.x + area.width); x++) {
                corner[y][x] = solid(image, x, y, colour, size);
            }
        }
        int blocks = 0;
        boolean[][] seen = new boolean[height][width];
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                if (corner[y][x] && !seen[y][x]) {
                    blocks++;
                    flood(corner, seen, x, y);
                }
            }
        }
        return blocks;
    }

    private static boolean solid(BufferedImage image, int x0, int y0, Color colour, int size) {
        for (int y = y0; y < y0 + size; y++) {
            for (int x = x0; x < x0 + size; x++) {
                if ((image.getRGB(x, y) & 0xFFFFFF) != (colour.getRGB() & 0xFFFFFF)) {
                    return false;
                }
            }
        }
        return true;
    }

    private static void flood(boolean[][] corner, boolean[][] seen, int x0, int y0) {
        ArrayDeque<int[]> todo = new ArrayDeque<>();
        todo.push(new int[] {x0, y0});
        while (!todo.isEmpty()) {
            int[] p = todo.pop();
            int x = p[0];
            int y = p[1];
            if (y < 0 || y >= corner.length || x < 0 || x >= corner[0].length || seen[y][x] || !corner[y][x]) {
                continue;
            }
            seen[y][x] = true;
            todo.push(new int[] {x + 1, y});
            todo.push(new int[] {x - 1, y});
            todo.push(new int[] {x, y + 1});
            todo.push(new int[] {x, y - 1});
        }
    }
}
