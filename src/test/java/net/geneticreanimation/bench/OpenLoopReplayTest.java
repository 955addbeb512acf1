package net.geneticreanimation.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;
import org.junit.jupiter.api.Test;

class OpenLoopReplayTest {
    private static final PhysicsSettings PHYSICS = RunConfig.defaults().physics();
    private static final int LIFESPAN = 400;

    @Test
    void openLoopTrajectoryIsTheClosedLoopOneBitForBit() {
        SplittableRandom random = new SplittableRandom(11);
        for (int g = 0; g < 6; g++) {
            Genome genome = Genome.random(Blueprint.ORIGINAL.genomeLength(), random.split());
            RestAngleRecording recording = OpenLoopReplay.record(genome, PHYSICS, LIFESPAN);
            Trial closedLoop = new Trial(genome, PHYSICS, Blueprint.ORIGINAL);
            OpenLoopReplay openLoop = new OpenLoopReplay(recording, PHYSICS);
            while (closedLoop.advance(1) == 1) {
                assertThat(openLoop.advance(1)).isEqualTo(1);
                assertSameBits(openLoop.pose(), closedLoop.pose(), "genome " + g + " step " + closedLoop.steps());
                if (closedLoop.steps() == LIFESPAN) {
                    break;
                }
            }
            assertThat(openLoop.finished()).isTrue();
            assertThat(openLoop.steps()).isEqualTo(closedLoop.steps());
        }
    }

    @Test
    void recordingEndsWithTheScoreOfAFullEvaluation() {
        Genome genome = Genome.random(Blueprint.ORIGINAL.genomeLength(), new SplittableRandom(5));
        RestAngleRecording recording = OpenLoopReplay.record(genome, PHYSICS, LIFESPAN);
        assertThat(recording.steps()).isEqualTo(LIFESPAN);
        assertThat(recording.score()).isEqualTo(Trial.evaluate(genome, PHYSICS, Blueprint.ORIGINAL, LIFESPAN));
    }

    @Test
    void replayStopsAtTheEndOfTheRecording() {
        Genome genome = Genome.random(Blueprint.ORIGINAL.genomeLength(), new SplittableRandom(6));
        OpenLoopReplay replay = new OpenLoopReplay(OpenLoopReplay.record(genome, PHYSICS, 50), PHYSICS);
        assertThat(replay.advance(80)).isEqualTo(50);
        assertThat(replay.advance(1)).isZero();
        assertThat(replay.finished()).isTrue();
    }

    private static void assertSameBits(Pose actual, Pose expected, String where) {
        for (int i = 0; i < expected.parts(); i++) {
            assertThat(Double.doubleToRawLongBits(actual.x(i))).as(where + " x" + i)
                    .isEqualTo(Double.doubleToRawLongBits(expected.x(i)));
            assertThat(Double.doubleToRawLongBits(actual.y(i))).as(where + " y" + i)
                    .isEqualTo(Double.doubleToRawLongBits(expected.y(i)));
            assertThat(Double.doubleToRawLongBits(actual.angle(i))).as(where + " angle" + i)
                    .isEqualTo(Double.doubleToRawLongBits(expected.angle(i)));
        }
    }
}
