package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** What a newcomer reads in the first minute, with no window. */
class FirstMinuteTest {
    @Test
    void theProgressSaysTheEliteIsKeptNotEvaluated() {
        assertThat(StatusBar.progressText(3, 8, 9, 10)).isEqualTo("generation 3: 8 of 9 evaluated, 1 elite kept");
        assertThat(StatusBar.progressText(0, 4, 10, 10)).isEqualTo("generation 0: 4 of 10 evaluated");
    }

    @Test
    void oncePressedF5IsNoLongerAskedFor() {
        assertThat(ReplayPanel.hintFor(RunState.AT_REST)).isEqualTo(WorldView.START_HINT);
        assertThat(ReplayPanel.hintFor(RunState.EVOLVING)).isEqualTo(WorldView.EVOLVING_HINT);
        assertThat(ReplayPanel.hintFor(RunState.WATCHED)).isEqualTo(WorldView.WATCHING_HINT);
    }
}
