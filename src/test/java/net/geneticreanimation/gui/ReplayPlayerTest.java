package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The replay player on the test's thread: its clock stepped by hand, its replays simulated as they are chosen. */
class ReplayPlayerTest {
    private static final RunConfig CONFIG = SmallRuns.config(1, 2, 600, 5);
    private final Genome genome = Genome.random(CONFIG.genomeLength(), new java.util.SplittableRandom(3));
    private final List<ReplayFrame> shown = new ArrayList<>();
    private final List<Runnable> ticks = new ArrayList<>();
    private ReplayPlayer player;

    @BeforeEach
    void newPlayer() {
        player = new ReplayPlayer(() -> { }, tick -> {
            ticks.add(tick);
            return new FrameClock() {
                @Override
                public void start() {
                }

                @Override
                public void stop() {
                }

                @Override
                public void setDelay(int ms) {
                }
            };
        }, new HandSteppedModel.SameThread());
        player.addView(shown::add);
    }

    private ReplayTrack track() {
        return new ReplayTrack("worm", genome, CONFIG.physics(), CONFIG.blueprint(), CONFIG.lifespan(), Double.NaN);
    }

    private void tick() {
        ticks.get(0).run();
    }

    private ReplayFrame lastShown() {
        return shown.get(shown.size() - 1);
    }

    @Test
    void seekingToAStepShowsTheFrameAReplayPlayedToThatStepShows() {
        player.play(track());
        while (player.step() < 400) {
            tick();
        }
        ReplayFrame played = lastShown();

        newPlayer();
        player.play(track());
        player.seek(played.step());

        assertThat(lastShown()).isNotSameAs(played);
        assertSameFrame(lastShown(), played);
    }

    @Test
    void aSingleStepPausesAndMovesOneStepEitherWay() {
        player.play(track());
        tick();
        int at = player.step();
        player.stepBy(1);
        assertThat(player.playing()).isFalse();
        assertThat(lastShown().step()).isEqualTo(at + 1);
        player.stepBy(-1);
        player.stepBy(-1);
        assertThat(lastShown().step()).isEqualTo(at - 1);
        tick();
        assertThat(player.step()).as("paused: the clock moves nothing").isEqualTo(at - 1);
    }

    @Test
    void seekingStaysWithinTheReplaysSteps() {
        player.play(track());
        player.seek(-5);
        assertThat(player.step()).isZero();
        player.seek(1_000_000);
        assertThat(player.step()).isEqualTo(CONFIG.lifespan());
        assertThat(player.atEnd()).isTrue();
    }

    @Test
    void eightTimesTheOriginalPaceIsOneOfTheSpeeds() {
        assertThat(ReplaySpeed.QUADRUPLE.faster()).isEqualTo(ReplaySpeed.EIGHT);
        assertThat(ReplaySpeed.EIGHT.stepsPerFrame()).isEqualTo(8 * ReplaySpeed.NORMAL.stepsPerFrame());
        assertThat(ReplaySpeed.EIGHT).hasToString("8x");
    }

    @Test
    void clearingShowsNothing() {
        player.play(track());
        player.clear();
        assertThat(player.track()).isNull();
        assertThat(shown).last().isNull();
    }

    static void assertSameFrame(ReplayFrame actual, ReplayFrame expected) {
        assertThat(actual.step()).isEqualTo(expected.step());
        assertThat(actual.fitness()).isEqualTo(expected.fitness());
        assertThat(Arrays.equals(actual.pose().xPx(), expected.pose().xPx())).isTrue();
        assertThat(Arrays.equals(actual.pose().yPx(), expected.pose().yPx())).isTrue();
        assertThat(Arrays.equals(actual.pose().angle(), expected.pose().angle())).isTrue();
        assertThat(Arrays.equals(actual.pose().touching(), expected.pose().touching())).isTrue();
        assertThat(Arrays.equals(actual.brain().nodes(), expected.brain().nodes())).isTrue();
        assertThat(Arrays.equals(actual.brain().inputs(), expected.brain().inputs())).isTrue();
    }
}
