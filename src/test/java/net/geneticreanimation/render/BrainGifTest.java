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
}
