package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.creature.PixelScale;
import org.jbox2d.common.Settings;
import org.junit.jupiter.api.Test;

/** What each model version computes beyond the settings: the skin of every box, and how jump counts. (Refusing unknown ones: cli.ModelVersionTest.) */
class ModelVersionTest {
    @Test
    void modelOneKeepsJbox2dsSkinAndModelTwoHasAHundredthOfAPixel() {
        PixelScale scale = new PixelScale(0.02);

        assertThat(ModelVersion.V1.skinMetres(scale)).isEqualTo(Settings.polygonRadius);
        assertThat(ModelVersion.V1.skinMetres(new PixelScale(0.1))).as("whatever the scale").isEqualTo(Settings.polygonRadius);
        assertThat(ModelVersion.V2.skinMetres(scale)).isEqualTo(scale.length(0.01));
        assertThat(ModelVersion.V2.skinMetres(new PixelScale(0.04))).isEqualTo(2 * ModelVersion.V2.skinMetres(scale));
    }

    @Test
    void modelThreeHasModelTwosSkinAndOnlyItsJumpCountsFromRest() {
        PixelScale scale = new PixelScale(0.02);

        assertThat(ModelVersion.V3.skinMetres(scale)).isEqualTo(ModelVersion.V2.skinMetres(scale));
        assertThat(ModelVersion.V3.jumpsFromRest()).isTrue();
        assertThat(ModelVersion.V2.jumpsFromRest()).isFalse();
        assertThat(ModelVersion.V1.jumpsFromRest()).isFalse();
    }

    @Test
    void eachVersionIsKeyedByItsNumberAndNewRunsGetTheNewest() {
        assertThat(ModelVersion.V1.key()).isEqualTo("1");
        assertThat(ModelVersion.V2.number()).isEqualTo(2);
        assertThat(ModelVersion.NEWEST).isEqualTo(ModelVersion.values()[ModelVersion.values().length - 1]);
        for (int i = 0; i < ModelVersion.values().length; i++) {
            assertThat(ModelVersion.values()[i].number()).as("numbered in order, from 1").isEqualTo(i + 1);
        }
    }
}
