package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Optional;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.BodyFile;
import org.junit.jupiter.api.Test;

/** A GIF shows the worm's 160 px of height, and more for a body that would not fit it. */
class ReplayGifViewTest {
    @Test
    void theWormAndTheSmallerShippedBodiesKeepTheirView() {
        for (String name : List.of("worm", "snake-12", "quadruped", "biped")) {
            assertThat(ReplayGif.viewHeightPx(BodyFile.shipped(name))).as(name).isEqualTo(ReplayGif.VIEW_HEIGHT_PX);
        }
        assertThat(ReplayGif.viewHeightPx(BodyDefinition.chain(12))).isEqualTo(ReplayGif.VIEW_HEIGHT_PX);
    }

    @Test
    void aBodyOfLargePartsGetsTheHeightItNeeds() {
        BodyDefinition big = new BodyDefinition("big", List.of(new BodyDefinition.Part("a", 300, 300, -200, 30, 0, 1),
                new BodyDefinition.Part("b", 300, 300, 115, 30, 0, 1)), List.of(new BodyDefinition.Joint("j", 0, 1,
                -42.5, 30, Optional.empty(), Optional.empty())), 1);

        // 300 px of body, the ground shown below it, room above it.
        assertThat(ReplayGif.viewHeightPx(big)).isEqualTo(300 + WorldPainter.GROUND_SHOWN_PX + 30);
    }

    @Test
    void aLongBodyGetsTheWidthItNeeds() {
        List<BodyDefinition.Part> parts = new java.util.ArrayList<>();
        List<BodyDefinition.Joint> joints = new java.util.ArrayList<>();
        for (int i = 0; i < 4; i++) {
            parts.add(new BodyDefinition.Part("p" + i, 200, 10, -280 + 210 * i, 170, 0, 1));
            if (i > 0) {
                joints.add(new BodyDefinition.Joint("j" + i, i - 1, i, -280 + 210 * i - 105, 170, Optional.empty(),
                        Optional.empty()));
            }
        }
        BodyDefinition snake = new BodyDefinition("long", parts, joints, 3);

        // 830 px long in a view three times as wide as high, with room on either side.
        assertThat(ReplayGif.viewHeightPx(snake)).isEqualTo(830 * 1.25 / 3, org.assertj.core.data.Offset.offset(1e-9));
    }
}
