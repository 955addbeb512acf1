package net.geneticreanimation.gui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.RunConfig;
import org.junit.jupiter.api.Test;

class TryOutTest {
    @Test
    void theQuadrupedStandsOnItsServos() throws Exception {
        RunConfig config = BodyRun.config(RunConfig.defaults(), BodyFile.shipped("quadruped"));

        TryOut.Result result = TryOut.drop(config, () -> false);

        assertThat(result.broke()).isFalse();
        assertThat(result.seconds()).isEqualTo(TryOut.SECONDS, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(result.startHeight()).isCloseTo(46, org.assertj.core.data.Offset.offset(1e-5));
        // Standing: the torso sinks a little onto its legs but stays far above lying on the ground (5 px).
        assertThat(result.endHeight()).isGreaterThan(30);
        assertThat(result.poses()).hasSize(result.steps() / TryOut.POSE_EVERY + 1);
    }

    @Test
    void theWormFallsToTheGroundAndLiesThere() throws Exception {
        TryOut.Result result = TryOut.drop(RunConfig.defaults(), () -> false);

        assertThat(result.broke()).isFalse();
        assertThat(result.startHeight()).isCloseTo(20, org.assertj.core.data.Offset.offset(1e-5));
        assertThat(result.endHeight()).isBetween(4.0, 6.0);
    }

    @Test
    void theSameDropTwiceIsTheSame() throws Exception {
        RunConfig config = BodyRun.config(RunConfig.defaults(), BodyFile.shipped("biped"));

        assertThat(TryOut.drop(config, () -> false).endHeight()).isEqualTo(TryOut.drop(config, () -> false).endHeight());
    }

    @Test
    void aCancelledDropStopsAtOnce() throws Exception {
        TryOut.Result result = TryOut.drop(RunConfig.defaults(), () -> true);

        assertThat(result.steps()).isZero();
    }

    @Test
    void theRunOfABodyHoldsItWhole() throws Exception {
        RunConfig config = BodyRun.config(RunConfig.defaults(), BodyFile.shipped("biped"));

        assertThat(config.toValues().get(net.geneticreanimation.io.Setting.BODY))
                .isEqualTo(BodyFile.inline(BodyFile.shipped("biped")));
    }
}
