package net.geneticreanimation.gui;

import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;
import java.util.function.Consumer;
import javax.swing.JComponent;

/**
 * Paints a view that changes every frame into an image in memory, then puts that image on the
 * screen in one piece. Drawn straight to the screen, each antialiased shape of an animal goes to
 * the X server as its own small mask, which made the window's drawing slow evolution badly
 * (docs/history/performance.md). Drawn here, the same picture costs the
 * shapes' rendering in this process and one image a frame. Keeps the image between frames, at
 * the screen's pixel scale, so it stays sharp on a scaled display. Confined to the Event
 * Dispatch Thread.
 */
final class SoftwareBuffer {
    private BufferedImage image;

    /** Paints {@code component}'s {@code width} x {@code height} logical pixels with {@code painter}, onto {@code screen}. */
    void paint(JComponent component, Graphics screen, Consumer<Graphics2D> painter) {
        int width = Math.max(1, component.getWidth());
        int height = Math.max(1, component.getHeight());
        AffineTransform device = ((Graphics2D) screen).getTransform();
        double scaleX = Math.max(1, device.getScaleX());
        double scaleY = Math.max(1, device.getScaleY());
        int pixelsWide = (int) Math.ceil(width * scaleX);
        int pixelsHigh = (int) Math.ceil(height * scaleY);
        if (image == null || image.getWidth() != pixelsWide || image.getHeight() != pixelsHigh) {
            image = new BufferedImage(pixelsWide, pixelsHigh, BufferedImage.TYPE_INT_RGB);
        }
        Graphics2D g = image.createGraphics();
        try {
            g.scale(scaleX, scaleY);
            g.setFont(component.getFont());
            painter.accept(g);
        } finally {
            g.dispose();
        }
        screen.drawImage(image, 0, 0, width, height, null);
    }
}
