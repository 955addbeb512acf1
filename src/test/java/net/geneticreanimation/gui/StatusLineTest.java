package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** The status line's words from values, with no window. */
class StatusLineTest {
    private static final StatusLine.Best BEST = new StatusLine.Best(123.456, 7);

    @Test
    void whileARunEvolvesTheLineIsItsRunningGenerationRateAndBest() {
        StatusLine.Progress progress = new StatusLine.Progress(8, 30, false, false, 41.25, BEST);
        assertThat(StatusLine.format(StatusLine.note("ignored"), progress)).isEqualTo("Generation 8 (9 of 30)."
                + " 41.3 evaluations/s. Best so far 123.46 px, first reached in generation 7.");
    }

    @Test
    void pausedItSaysWhetherTheRunningGenerationHasFinished() {
        assertThat(StatusLine.format(StatusLine.READY, new StatusLine.Progress(8, 30, true, false, 0, null)))
                .isEqualTo("Pausing after generation 8.");
        assertThat(StatusLine.format(StatusLine.READY, new StatusLine.Progress(8, 30, true, true, 0, null)))
                .isEqualTo("Paused after generation 8.");
    }

    @Test
    void atRestTheLineIsTheLatestMessage() {
        assertThat(StatusLine.format(StatusLine.note("Saved x."), null)).isEqualTo("Saved x.");
    }

    @Test
    void onlyReadinessAndAReplaysOwnMessageGiveWayToTheNextReplay() {
        assertThat(StatusLine.READY.kind().givesWayToReplay()).isTrue();
        assertThat(StatusLine.replaying("a").kind().givesWayToReplay()).isTrue();
        assertThat(StatusLine.note("Opened x.").kind().givesWayToReplay()).isFalse();
        assertThat(StatusLine.Kind.PROBLEM.givesWayToReplay()).isFalse();
    }

    @Test
    void aRunStoppedShortSaysHowToContinueIt() {
        StatusLine.Message stopped = StatusLine.ended(3, true, null, BEST, Path.of("runs/a"), true);
        assertThat(stopped.text()).isEqualTo("Stopped after 3 generations. Best so far 123.46 px, first reached in"
                + " generation 7. Files: runs/a. File > Continue run (Ctrl+Shift+R) continues it.");
        assertThat(stopped.kind()).isEqualTo(StatusLine.Kind.NOTE);
    }

    @Test
    void aFailedRunIsAProblem() {
        StatusLine.Message failed = StatusLine.ended(3, false, "disk full", null, Path.of("runs/a"), false);
        assertThat(failed.text()).isEqualTo("Run failed: disk full. Files: runs/a.");
        assertThat(failed.kind()).isEqualTo(StatusLine.Kind.PROBLEM);
    }
}
