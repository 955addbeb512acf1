package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.gui.ReplaySpeed;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.sim.ReplayTrackTest;
import net.geneticreanimation.testing.Pixels;
import org.junit.jupiter.api.Test;

/** GIFs read back with ImageIO: frames, per-frame delay and the loop extension. */
class GifWriterTest {
    private static final String FORMAT = "javax_imageio_gif_image_1.0";

    /** What a GIF holds, as ImageIO reads it. */
    record ReadGif(int frames, List<Integer> delays, boolean loopsForever, int width, int height,
                   BufferedImage first) {
        static ReadGif of(byte[] gif) throws IOException {
            ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
            try (ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(gif))) {
                reader.setInput(in);
                int frames = reader.getNumImages(true);
                List<Integer> delays = new ArrayList<>();
                boolean loops = false;
                for (int i = 0; i < frames; i++) {
                    IIOMetadataNode root = (IIOMetadataNode) reader.getImageMetadata(i).getAsTree(FORMAT);
                    IIOMetadataNode control = (IIOMetadataNode) root.getElementsByTagName("GraphicControlExtension").item(0);
                    delays.add(Integer.parseInt(control.getAttribute("delayTime")));
                    if (i == 0) {
                        loops = loopsForever(root);
                    }
                }
                BufferedImage first = reader.read(0);
                return new ReadGif(frames, delays, loops, first.getWidth(), first.getHeight(), first);
            } finally {
                reader.dispose();
            }
        }

        private static boolean loopsForever(IIOMetadataNode root) {
            var applications = root.getElementsByTagName("ApplicationExtension");
            for (int i = 0; i < applications.getLength(); i++) {
                IIOMetadataNode app = (IIOMetadataNode) applications.item(i);
                if ("NETSCAPE".equals(app.getAttribute("applicationID"))) {
                    byte[] data = (byte[]) app.getUserObject();
                    return data.length == 3 && data[0] == 1 && data[1] == 0 && data[2] == 0;
                }
            }
            return false;
        }
    }

    @Test
    void framesDelayAndLoopReadBack() throws IOException {
        byte[] gif;
        try (GifWriter writer = new GifWriter(7)) {
            for (int i = 0; i < 5; i++) {
                BufferedImage image = new BufferedImage(40, 30, BufferedImage.TYPE_INT_RGB);
                Graphics2D g = image.createGraphics();
                g.setColor(new Color(40 * i, 100, 200));
                g.fillRect(0, 0, 40, 30);
                g.dispose();
                writer.add(image);
            }
            gif = writer.toBytes();
        }

        ReadGif read = ReadGif.of(gif);

        assertThat(read.frames()).isEqualTo(5);
        assertThat(read.delays()).containsOnly(7);
        assertThat(read.loopsForever()).isTrue();
        assertThat(read.width()).isEqualTo(40);
        assertThat(read.height()).isEqualTo(30);
    }

    @Test
    void aReplayGifShowsEveryTwentyFourthStepAndTheLastAtTheOnexPace() throws Exception {
        ReplayTrack track = new ReplayTrack("gif", ReplayTrackTest.genome(4), ReplayTrackTest.PHYSICS, Blueprint.ORIGINAL, 100, Double.NaN);
        track.simulate();

        ReadGif read = ReadGif.of(ReplayGif.encode(track));

        // Steps 0, 24, 48, 72, 96 and the last, 100.
        assertThat(read.frames()).isEqualTo(6).isEqualTo(ReplayGif.frameCount(100));
        assertThat(read.delays()).containsOnly(ReplayGif.DELAY_CENTISECONDS);
        assertThat(read.loopsForever()).isTrue();
        assertThat(read.width()).isEqualTo(ReplayGif.WIDTH);
        // The indexed frames keep the original's colours exactly.
        assertThat(read.first().getRGB(240, 40) & 0xFFFFFF).isEqualTo(WorldPainter.BACKGROUND.getRGB() & 0xFFFFFF);
        assertThat(read.first().getRGB(240, 150) & 0xFFFFFF).isEqualTo(WorldPainter.GROUND_FILL.getRGB() & 0xFFFFFF);
        assertThat(Pixels.count(read.first(), WorldPainter.WORM_OUTLINE, 0)).isGreaterThan(100);
        // 24 steps per 5 cs is the viewer's 1x pace of 8 steps per frame at 60 frames/s.
        assertThat(ReplayGif.STEPS_PER_FRAME * 100.0 / ReplayGif.DELAY_CENTISECONDS)
                .isEqualTo(ReplaySpeed.NORMAL.stepsPerFrame() * ReplaySpeed.FRAMES_PER_SECOND);
    }

    @Test
    void aLargerGifWithTheWholeGenerationAndTheBrainIsAskedFor() throws Exception {
        ReplayTrack track = new ReplayTrack("gif", ReplayTrackTest.genome(4), ReplayTrackTest.PHYSICS, Blueprint.ORIGINAL,
                50, Double.NaN);
        java.util.List<ReplayTrack> others = new java.util.ArrayList<>();
        for (int k = 5; k < 8; k++) {
            others.add(new ReplayTrack("", ReplayTrackTest.genome(k), ReplayTrackTest.PHYSICS, Blueprint.ORIGINAL, 50,
                    Double.NaN));
        }
        java.nio.file.Path file = java.nio.file.Files.createTempFile("whole", ".gif");
        ReplayGif.write(track, new ReplayGif.Options(2, others, NodeRoles.of(Blueprint.ORIGINAL)), file);

        ReadGif read = ReadGif.of(java.nio.file.Files.readAllBytes(file));
        java.nio.file.Files.delete(file);
        assertThat(read.width()).as("960 px of world, 320 of brain").isEqualTo(1280);
        assertThat(read.height()).isEqualTo(320);
        assertThat(others).allMatch(ReplayTrack::complete);
        ReadGif alone = ReadGif.of(ReplayGif.encode(track, new ReplayGif.Options(2, java.util.List.of(), null)));
        assertThat(alone.width()).isEqualTo(960);
        assertThat(Pixels.count(read.first(), BrainPainter.NEUTRAL, 8)).as("the brain's resting nodes")
                .isGreaterThan(Pixels.count(alone.first(), BrainPainter.NEUTRAL, 8));
    }
}
