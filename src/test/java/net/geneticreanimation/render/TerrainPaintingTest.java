package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.List;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.Medium;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.TerrainFeature;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.sim.ReplayTrackTest;
import net.geneticreanimation.testing.Pixels;
import org.junit.jupiter.api.Test;

/** The terrain and the water painted with the world: pixels say where the ground and the water are. */
class TerrainPaintingTest {
    private static final int WIDTH = 800;
    private static final int HEIGHT = 250;
    /** A hurdle 30 px high and 20 px thick, its left face at x = -100. */
    private static final Terrain HURDLE = Terrain.of("hurdle", 1, List.of(), List.of(new Terrain.Feature(
            TerrainFeature.HURDLE, List.of(30.0, 20.0, -100.0, 0.0, 1.0))));

    private static BufferedImage paintStart(PhysicsSettings physics) throws InterruptedException {
        ReplayTrack track = new ReplayTrack("start", ReplayTrackTest.genome(2), physics, Blueprint.ORIGINAL, 1,
                Double.NaN);
        track.simulate();
        BufferedImage image = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, track.frame(0));
        g.dispose();
        return image;
    }

    @Test
    void aHurdleIsGroundWhereTheFlatWorldHasSky() throws InterruptedException {
        BufferedImage flat = paintStart(ReplayTrackTest.PHYSICS);
        BufferedImage hurdle = paintStart(ReplayTrackTest.PHYSICS.toBuilder().terrain(HURDLE).build());

        // The view's left edge is x = -400 px at a scale of 1. On flat ground the ground's top is at image
        // y = 190; with the hurdle in view the camera keeps its top (y = 160) where the ground's top would be,
        // 30 px lower: the hurdle's middle (x = -90, y = 175) is image (310, 205).
        assertThat(Pixels.near(flat.getRGB(310, 175), WorldPainter.BACKGROUND, 3)).isTrue();
        assertThat(Pixels.near(hurdle.getRGB(310, 205), WorldPainter.GROUND_FILL, 3)).isTrue();
        assertThat(Pixels.near(hurdle.getRGB(310, 185), WorldPainter.BACKGROUND, 3)).isTrue();
        // Beside it, the ground's top at image y = 220.
        assertThat(Pixels.near(hurdle.getRGB(500, 225), WorldPainter.GROUND_FILL, 3)).isTrue();
        assertThat(Pixels.near(hurdle.getRGB(500, 215), WorldPainter.BACKGROUND, 3)).isTrue();
    }

    @Test
    void waterFillsTheViewAboveTheGround() throws InterruptedException {
        BufferedImage water = paintStart(ReplayTrackTest.PHYSICS.toBuilder().medium(Medium.WATER).build());

        assertThat(Pixels.near(water.getRGB(700, 30), WaterPainter.WATER, 3)
                || Pixels.near(water.getRGB(700, 30), WaterPainter.LINES, 3)).isTrue();
        assertThat(Pixels.near(water.getRGB(700, 225), WorldPainter.GROUND_FILL, 3)).isTrue();
    }
}
