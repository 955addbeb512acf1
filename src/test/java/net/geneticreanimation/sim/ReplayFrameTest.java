package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Pose;
import org.junit.jupiter.api.Test;

/** One frame of a replay: a pose of its body, and whether the finished replay matched its record. */
class ReplayFrameTest {
    private static Pose pose(int parts) {
        return new Pose(new double[parts], new double[parts], new double[parts]);
    }

    private static ReplayFrame frame(boolean finished, double fitness, double recorded) {
        return new ReplayFrame("c", pose(5), 0, 10, 10, fitness, false, finished, recorded, 0.02);
    }

    @Test
    void aFinishedReplayMatchesItsRecordOnlyExactly() {
        assertThat(frame(true, 12.5, 12.5).matchesRecord()).isTrue();
        assertThat(frame(true, 12.5, Math.nextUp(12.5)).matchesRecord()).isFalse();
        assertThat(frame(false, 12.5, 12.5).matchesRecord()).as("not yet finished").isFalse();
        assertThat(frame(true, 12.5, Double.NaN).matchesRecord()).as("nothing recorded").isFalse();
    }

    @Test
    void aWormsFrameIsOfTheChainOfItsPartsWithTheOriginalsEffectorsByDefault() {
        ReplayFrame frame = frame(true, 1, 1);

        assertThat(frame.body()).isEqualTo(BodyDefinition.chain(5));
        assertThat(frame.brain()).isSameAs(BrainReading.NONE);
        assertThat(frame.effectors()).isEqualTo(ReplayFrame.Effectors.ORIGINAL);
        assertThat(frame.driveOf(0)).isEqualTo(JointKind.ORIGINAL);
        assertThat(ReplayFrame.Effectors.ORIGINAL.bristles()).isFalse();
        assertThat(new ReplayFrame.Effectors(JointKind.MUSCLE, 3).bristles()).isTrue();
    }

    @Test
    void aPoseOfAnotherBodyIsRefused() {
        assertThatThrownBy(() -> new ReplayFrame("c", pose(3), 0, 0, 10, 0, false, false, Double.NaN, 0.02,
                BrainReading.NONE, ReplayFrame.Effectors.ORIGINAL, BodyDefinition.chain(5)))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("the pose has 3 parts, the body 5");
    }
}
