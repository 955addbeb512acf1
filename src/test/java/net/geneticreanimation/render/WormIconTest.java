package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

/** The icon: the committed files are what WormIcon draws, at every size desktops use, and the worm is there. */
class WormIconTest {
    private static final Path ICONS = Path.of("packaging", "icons");

    @Test
    void theCommittedIconFilesAreTheOnesDrawn() throws Exception {
        for (Map.Entry<String, byte[]> file : IconFiles.all().entrySet()) {
            Path committed = ICONS.resolve(file.getKey());
            assertThat(Files.readAllBytes(committed))
                    .as(committed + " differs from what WormIcon draws; write them again with: java -cp "
                            + "target/genetic-reanimation.jar net.geneticreanimation.render.IconFiles")
                    .isEqualTo(file.getValue());
        }
    }

    @Test
    void eachSizeIsSquareAndShowsTheWormsGreenOnTheDarkBackground() {
        for (int size : WormIcon.SIZES) {
            BufferedImage icon = WormIcon.draw(size);
            assertThat(icon.getWidth()).isEqualTo(size);
            assertThat(icon.getHeight()).isEqualTo(size);
            int green = 0;
            for (int y = 0; y < size; y++) {
                for (int x = 0; x < size; x++) {
                    if (icon.getRGB(x, y) == WorldPainter.WORM_OUTLINE.getRGB()) {
                        green++;
                    }
                }
            }
            // The worm, in its pure green (edges are blended), covers over a twentieth of the icon at every size.
            assertThat(green).as("worm pixels at " + size + " px").isGreaterThan(size * size / 20);
            assertThat(icon.getRGB(size / 2, size / 10)).as("background at " + size + " px")
                    .isEqualTo(Palette.BACKGROUND.getRGB());
        }
    }

    @Test
    void theWindowsIconHoldsEverySizeAsAReadablePng() throws Exception {
        ByteBuffer ico = ByteBuffer.wrap(IconFiles.ico(WormIcon.SIZES)).order(ByteOrder.LITTLE_ENDIAN);
        assertThat(ico.getShort(2)).isEqualTo((short) 1);
        assertThat(ico.getShort(4)).isEqualTo((short) WormIcon.SIZES.size());
        for (int i = 0; i < WormIcon.SIZES.size(); i++) {
            int entry = 6 + 16 * i;
            byte[] png = new byte[ico.getInt(entry + 8)];
            ico.get(ico.getInt(entry + 12), png);
            assertThat(ImageIO.read(new ByteArrayInputStream(png)).getWidth()).isEqualTo(WormIcon.SIZES.get(i));
        }
    }

    @Test
    void theMacOsIconsLengthIsItsOwn() {
        byte[] icns = IconFiles.icns();
        assertThat(new String(icns, 0, 4, java.nio.charset.StandardCharsets.US_ASCII)).isEqualTo("icns");
        assertThat(ByteBuffer.wrap(icns, 4, 4).getInt()).isEqualTo(icns.length);
    }
}
