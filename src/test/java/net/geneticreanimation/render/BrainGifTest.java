package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.List;
import javax.imageio.ImageIO;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.sim.ReplayTrackTest;
import net.geneticreanimation.testing.Pixels;
import org.junit.jupiter.api.Test;

/** A GIF with the brain keeps the brain's colours, blue included, and room for its legend at the smallest size. */
class BrainGifTest {
    /** The original's 5-node brain with every weight negative, so every arc is blue. */
    private static Genome allNegative() {
        double[] genes = new double[Blueprint.ORIGINAL.brain().nodes() * Blueprint.ORIGINAL.brain().nodes()];
        java.util.Arrays.fill(genes, -0.8);
        return new Genome(genes);
    }

    private static BufferedImage firstFrame(byte[] gif) throws IOException {
        return ImageIO.read(new ByteArrayInputStream(gif));
    }

    @Test
    void aNegativeWeightIsBlueInTheGifAsOnScreen() throws IOException, InterruptedException {
        ReplayTrack track = new ReplayTrack("gif", allNegative(), ReplayTrackTest.PHYSICS, Blueprint.ORIGINAL, 30,
                Double.NaN);
        track.simulate();
        ReplayGif.Options options = new ReplayGif.Options(1, List.of(), NodeRoles.of(Blueprint.ORIGINAL));

        BufferedImage frame = firstFrame(ReplayGif.encode(track, options));

        assertThat(frame.getWidth()).isEqualTo(ReplayGif.WIDTH + ReplayGif.MIN_BRAIN_PX);
        assertThat(frame.getHeight()).isEqualTo(ReplayGif.MIN_BRAIN_PX);
        BufferedImage brain = frame.getSubimage(ReplayGif.WIDTH, 0, ReplayGif.MIN_BRAIN_PX, ReplayGif.MIN_BRAIN_PX);
        // The legend's -1 swatch, drawn in the negative colour itself, and the arcs' blue.
        assertThat(Pixels.count(brain, BrainPainter.NEGATIVE, 6)).as("pixels of the brain's blue").isGreaterThan(60);
        BufferedImage world = frame.getSubimage(0, 0, ReplayGif.WIDTH, ReplayGif.HEIGHT);
        assertThat(Pixels.count(world, BrainPainter.NEGATIVE, 6)).as("no blue in the world").isZero();
    }

    @Test
    void theSmallestGifsBrainIsNoSmallerThanItsLegendNeeds() {
        ReplayGif.Options small = new ReplayGif.Options(1, List.of(), NodeRoles.of(Blueprint.ORIGINAL));
        ReplayGif.Options large = new ReplayGif.Options(3, List.of(), NodeRoles.of(Blueprint.ORIGINAL));

        assertThat(small.brainSide()).isEqualTo(ReplayGif.MIN_BRAIN_PX);
        assertThat(large.brainSide()).isEqualTo(3 * ReplayGif.HEIGHT);
        assertThat(large.width()).isEqualTo(4 * 480);
        assertThat(new ReplayGif.Options(1, List.of(), null).height()).isEqualTo(ReplayGif.HEIGHT);
    }

    /**
     * A GIF with the brain draws each frame over the one before, leaving what did not change:
     * shown as a viewer shows it, every frame is the frame drawn whole, and the file is smaller.
     */
    @Test
    void framesDrawnOverTheOneBeforeShowWhatWholeFramesShow() throws Exception {
        ReplayTrack track = new ReplayTrack("gif", ReplayTrackTest.genome(4), ReplayTrackTest.PHYSICS,
                Blueprint.ORIGINAL, 200, Double.NaN);
        track.simulate();
        ReplayGif.Options options = new ReplayGif.Options(1, List.of(), NodeRoles.of(Blueprint.ORIGINAL));
        byte[] over = ReplayGif.encode(track, options, true);
        byte[] whole = ReplayGif.encode(track, options, false);

        List<BufferedImage> shown = frames(over);
        List<BufferedImage> drawn = frames(whole);
        assertThat(shown).hasSameSizeAs(drawn);
        BufferedImage canvas = new BufferedImage(options.width(), options.height(), BufferedImage.TYPE_INT_RGB);
        for (int f = 0; f < shown.size(); f++) {
            java.awt.Graphics2D g = canvas.createGraphics();
            g.drawImage(shown.get(f), 0, 0, null);
            g.dispose();
            BufferedImage expected = drawn.get(f);
            for (int y = 0; y < canvas.getHeight(); y += 3) {
                for (int x = 0; x < canvas.getWidth(); x += 3) {
                    assertThat(canvas.getRGB(x, y) & 0xFFFFFF).as("frame %d at %d, %d", f, x, y)
                            .isEqualTo(expected.getRGB(x, y) & 0xFFFFFF);
                }
            }
        }
        assertThat(over.length).as("bytes drawn over the one before").isLessThan(whole.length);
    }

    private static List<BufferedImage> frames(byte[] gif) throws IOException {
        javax.imageio.ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
        try (javax.imageio.stream.ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(gif))) {
            reader.setInput(in);
            List<BufferedImage> frames = new java.util.ArrayList<>();
            for (int i = 0; i < reader.getNumImages(true); i++) {
                frames.add(reader.read(i));
            }
            return frames;
        } finally {
            reader.dispose();
        }
    }
}
