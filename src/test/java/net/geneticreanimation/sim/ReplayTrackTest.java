package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;

import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.RunConfig;
import org.junit.jupiter.api.Test;

public class ReplayTrackTest {
    public static final PhysicsSettings PHYSICS = RunConfig.defaults().physics();

    public static Genome genome(long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        double[] genes = new double[Blueprint.ORIGINAL.genomeLength()];
        for (int i = 0; i < genes.length; i++) {
            genes[i] = random.nextDouble(-1, 1);
        }
        return new Genome(genes);
    }

    @Test
    void aReplayEndsWithExactlyTheFitnessEvaluationGives() throws InterruptedException {
        Genome genome = genome(3);
        Score evaluated = Trial.evaluate(genome, PHYSICS, Blueprint.ORIGINAL, 500);
        ReplayTrack track = new ReplayTrack("test", genome, PHYSICS, Blueprint.ORIGINAL, 500, evaluated.fitness());

        track.simulate();

        assertThat(track.complete()).isTrue();
        assertThat(track.available()).isEqualTo(501);
        assertThat(track.finalScore()).isEqualTo(evaluated);
        ReplayFrame last = track.frame(500);
        assertThat(last.finished()).isTrue();
        assertThat(last.fitness()).isEqualTo(evaluated.fitness());
        assertThat(last.matchesRecord()).isTrue();
    }

    @Test
    void everyStepShowsThePoseTheTrialHadThen() throws InterruptedException {
        Genome genome = genome(5);
        ReplayTrack track = new ReplayTrack("test", genome, PHYSICS, Blueprint.ORIGINAL, 120, Double.NaN);
        track.simulate();
        Trial trial = new Trial(genome, PHYSICS, Blueprint.ORIGINAL);
        trial.advance(77);
        Pose expected = trial.pose();

        Pose shown = track.frame(77).pose();

        for (int i = 0; i < BodyDefinition.WORM.partCount(); i++) {
            assertThat(shown.x(i)).isEqualTo((float) expected.x(i));
            assertThat(shown.y(i)).isEqualTo((float) expected.y(i));
            assertThat(shown.angle(i)).isEqualTo((float) expected.angle(i));
        }
        assertThat(track.frame(77).finished()).isFalse();
        assertThat(track.frame(77).fitness()).isEqualTo(trial.score().fitness());
    }

    @Test
    void theFirstFrameIsTheWormLyingAtItsStart() throws InterruptedException {
        ReplayTrack track = new ReplayTrack("test", genome(1), PHYSICS, Blueprint.ORIGINAL, 10, Double.NaN);
        track.simulate();

        ReplayFrame first = track.frame(0);

        assertThat(first.step()).isZero();
        assertThat(first.fitness()).isZero();
        assertThat(first.startXPx()).isCloseTo(BodyDefinition.segmentXPx(BodyDefinition.WORM.tracked()), offset(1e-3));
    }
}
