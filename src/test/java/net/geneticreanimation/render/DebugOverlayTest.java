package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.util.List;
import javax.imageio.ImageIO;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.sim.ReplayTrackTest;
import net.geneticreanimation.testing.Pixels;
import org.junit.jupiter.api.Test;

/** Debug drawing over a real replay, on screen and in a GIF: each of its marks is drawn. */
class DebugOverlayTest {
    private static ReplayTrack simulated(int steps) throws InterruptedException {
        ReplayTrack track = new ReplayTrack("debug", ReplayTrackTest.genome(4), ReplayTrackTest.PHYSICS,
                Blueprint.ORIGINAL, steps, Double.NaN);
        track.simulate();
        return track;
    }

    @Test
    void contactsCentresAnchorsAndThePathAreDrawnOverTheWorld() throws InterruptedException {
        ReplayTrack track = simulated(600);
        WorldPainter painter = new WorldPainter(160);
        BufferedImage plain = new BufferedImage(480, 160, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = plain.createGraphics();
        painter.paint(g, 480, 160, track.frame(track.lastStep()));
        g.dispose();
        BufferedImage debug = new BufferedImage(480, 160, BufferedImage.TYPE_INT_RGB);
        g = debug.createGraphics();
        painter.paint(g, 480, 160, track.frame(track.lastStep()));
        DebugOverlay.paint(g, painter, 480, 160, track.frame(track.lastStep()), 0, 0,
                new TrackedPath().upTo(track, track.lastStep()));
        g.dispose();

        for (java.awt.Color colour : DebugOverlay.COLOURS) {
            assertThat(Pixels.count(plain, colour, 8)).as("%s without the overlay", colour).isZero();
            assertThat(Pixels.count(debug, colour, 8)).as("%s with it", colour).isPositive();
        }
    }

    @Test
    void theTrackedPathGrowsWithTheReplayAndStartsAgainForAStepBack() throws InterruptedException {
        ReplayTrack track = simulated(100);
        TrackedPath path = new TrackedPath();
        assertThat(path.upTo(track, 40)).hasSize(2 * (40 / TrackedPath.EVERY + 1) + 2);
        assertThat(path.upTo(track, 100)).hasSize(2 * (100 / TrackedPath.EVERY + 1) + 2);
        assertThat(path.upTo(track, 8)).hasSize(2 * 2 + 2);
        double[] last = path.upTo(track, 100);
        int tracked = track.frame(100).body().tracked();
        assertThat(last[last.length - 2]).isEqualTo(track.frame(100).pose().x(tracked));
    }

    @Test
    void aGifWithDebugDrawingKeepsItsColours() throws Exception {
        ReplayTrack track = simulated(300);
        byte[] gif = ReplayGif.encode(track, new ReplayGif.Options(1, List.of(), null, true));
        BufferedImage first = ImageIO.read(new ByteArrayInputStream(gif));

        assertThat(Pixels.count(first, DebugOverlay.CENTRE, 8)).as("centres of mass in the GIF").isPositive();
        assertThat(Pixels.count(first, DebugOverlay.ANCHOR, 8)).as("joint anchors in the GIF").isPositive();
    }
}
