package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.sim.ReplayFrame;
import org.junit.jupiter.api.Test;

class GifPaletteTest {
    private static BufferedImage paintedWorld() {
        double[] x = new double[BodyDefinition.WORM.partCount()];
        double[] y = new double[BodyDefinition.WORM.partCount()];
        double[] angle = new double[BodyDefinition.WORM.partCount()];
        for (int i = 0; i < BodyDefinition.WORM.partCount(); i++) {
            x[i] = BodyDefinition.segmentXPx(i);
            y[i] = BodyDefinition.WORM_Y_PX - 20 * i;
            angle[i] = 0.3 * i;
        }
        ReplayFrame frame = new ReplayFrame("palette", new Pose(x, y, angle), BodyDefinition.segmentXPx(4), 100, 4000, 12.5,
                false, false, 12.5, 0.02);
        BufferedImage image = new BufferedImage(480, 160, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new WorldPainter(160).paint(g, 480, 160, frame);
        g.dispose();
        return image;
    }

    @Test
    void theWorldViewsColoursMapToThemselves() {
        GifPalette palette = GifPalette.ofWorldView();
        for (Color colour : new Color[] {WorldPainter.BACKGROUND, WorldPainter.GROUND_FILL, WorldPainter.GROUND_OUTLINE,
                WorldPainter.WORM_FILL, WorldPainter.WORM_OUTLINE, WorldPainter.TEXT}) {
            BufferedImage one = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
            one.setRGB(0, 0, colour.getRGB());
            assertThat(palette.index(one).getRGB(0, 0)).as("%s", colour).isEqualTo(colour.getRGB());
        }
        assertThat(palette.size()).isLessThanOrEqualTo(256);
    }

    @Test
    void anIndexedPictureStaysCloseToThePaintedOne() {
        BufferedImage painted = paintedWorld();

        BufferedImage indexed = GifPalette.ofWorldView().index(painted);

        int worst = 0;
        for (int y = 0; y < painted.getHeight(); y++) {
            for (int x = 0; x < painted.getWidth(); x++) {
                Color a = new Color(painted.getRGB(x, y));
                Color b = new Color(indexed.getRGB(x, y));
                worst = Math.max(worst, Math.max(Math.abs(a.getRed() - b.getRed()),
                        Math.max(Math.abs(a.getGreen() - b.getGreen()), Math.abs(a.getBlue() - b.getBlue()))));
            }
        }
        assertThat(worst).as("largest error of a channel, of 255").isLessThanOrEqualTo(24);
    }
}
