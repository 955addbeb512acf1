package net.geneticreanimation.render;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import net.geneticreanimation.io.AtomicFiles;

/**
 * Records a replay to an animated GIF that loops, at the viewer's 1x pace: the original
 * showed 8 physics steps per frame at 60 frames/s (480 steps/s), and a GIF here shows
 * {@link #STEPS_PER_FRAME} steps per frame for {@link #DELAY_CENTISECONDS} cs, which is the
 * same 480 steps/s with a third of the frames, so a whole life of 4000 steps is 168 frames and
 * a few hundred kilobytes. It shows the world at the original's size, one image pixel per
 * original pixel, 480 x 160 of it. The last frame (the final and recorded fitness) is always shown.
 * Needs no display. Stateless and thread-safe.
 */
public final class ReplayGif {
    public static final int STEPS_PER_FRAME = 24;
    public static final int DELAY_CENTISECONDS = 5;
    public static final int WIDTH = 480;
    public static final int HEIGHT = 160;
    /** The GIF shows 160 px of the world's height at full size: the worm as large as in the original window. */
    static final double VIEW_HEIGHT_PX = HEIGHT;

    private ReplayGif() {
    }

    /**
     * Writes {@code track} to {@code file} atomically, first simulating it on the calling thread
     * unless it is complete. A track another thread is simulating must not be given.
     *
     * @return the number of frames written
     */
    public static int write(ReplayTrack track, Path file) throws IOException, InterruptedException {
        if (!track.complete()) {
            track.simulate();
        }
        byte[] gif = encode(track);
        AtomicFiles.write(file, gif);
        return frameCount(track.lastStep());
    }

    /** The GIF of a simulated track. */
    static byte[] encode(ReplayTrack track) throws IOException {
        WorldPainter painter = new WorldPainter(VIEW_HEIGHT_PX);
        GifPalette palette = GifPalette.ofWorldView();
        BufferedImage image = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        try (GifWriter gif = new GifWriter(DELAY_CENTISECONDS)) {
            int last = track.lastStep();
            for (int step = 0; ; step = Math.min(step + STEPS_PER_FRAME, last)) {
                Graphics2D g = image.createGraphics();
                painter.paint(g, WIDTH, HEIGHT, track.frame(step));
                g.dispose();
                gif.add(palette.index(image));
                if (step == last) {
                    break;
                }
            }
            return gif.toBytes();
        }
    }

    /** Frames of a GIF of a replay whose last step is {@code lastStep}: every 24th step and the last. */
    public static int frameCount(int lastStep) {
        return (lastStep + STEPS_PER_FRAME - 1) / STEPS_PER_FRAME + 1;
    }
}
