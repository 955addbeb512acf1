package net.geneticreanimation.gui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import org.junit.jupiter.api.Test;

/** {@link BodyRun}: the window's settings with the editor's body, checked as any run's. */
class BodyRunSettingsTest {
    private static RunConfig wormOf(int segments) throws InvalidSettingException {
        return RunConfig.from(RunConfig.defaults().toSettingValues("test").with(Setting.SEGMENTS,
                Integer.toString(segments), "test"));
    }

    @Test
    void aBodyTakesThePlaceOfAWormOfAnyLength() throws Exception {
        RunConfig config = BodyRun.config(wormOf(7), BodyFile.shipped("biped"));

        assertThat(config.blueprint().body()).isEqualTo(BodyFile.shipped("biped"));
        assertThat(config.seed()).isEqualTo(RunConfig.defaults().seed());
    }

    @Test
    void theWormStaysTheWormOfItsLength() throws Exception {
        RunConfig config = BodyRun.config(RunConfig.defaults(), BodyDefinition.chain(7));

        assertThat(config.blueprint().body().isWorm()).isTrue();
        assertThat(config.toValues().get(Setting.SEGMENTS)).isEqualTo("7");
        assertThat(config.toValues().get(Setting.BODY)).isEqualTo("worm");
    }

    @Test
    void aBodyTheRunsSettingsCannotDriveIsRefusedAsTheSettingsAre() {
        // A part of 4 x 4 px at density 0.01 weighs 0.0008 of a segment: too light for the original's joint.
        BodyDefinition tiny = BodyDraft.empty("light").addPart(20, 10, -330, 170).addPart(4, 4, -310, 170)
                .densityOf(1, 0.01).addJoint(0, 1, -316, 170).body().orElseThrow();

        assertThatThrownBy(() -> BodyRun.config(RunConfig.defaults(), tiny)).isInstanceOf(InvalidSettingException.class)
                .hasMessageContaining("its part p1 weighs").hasMessageContaining("choose another joint");
    }
}
