package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.RunConfig;
import org.junit.jupiter.api.Test;

/** The window keeps each generation's lives as they are evaluated; keeping must change nothing. */
class RecordingLifeTest {
    private static final int LIFESPAN = 600;
    private static final RunConfig CONFIG = RunConfig.defaults();

    private static List<Generation> evolve(Life life, int generations, List<List<ReplayTrack>> taken,
                                           RecordingLife recorder) throws InterruptedException {
        try (ParallelEvaluator evaluator = new ParallelEvaluator(life, 2)) {
            Evolution evolution = new Evolution(new GeneticAlgorithm(CONFIG.ga()), evaluator, 11);
            List<Generation> run = new ArrayList<>();
            Generation current = evolution.first(evolution.randomPopulation(CONFIG.genomeLength()),
                    Evaluator.Progress.NONE);
            run.add(current);
            if (recorder != null) {
                taken.add(recorder.take(current));
            }
            for (int g = 1; g < generations; g++) {
                current = evolution.next(current, Evaluator.Progress.NONE);
                run.add(current);
                if (recorder != null) {
                    taken.add(recorder.take(current));
                }
            }
            return run;
        }
    }

    @Test
    void keepingTheLivesChangesNoResult() throws InterruptedException {
        List<Generation> plain = evolve(Life.of(CONFIG.physics(), CONFIG.blueprint(), LIFESPAN), 4, null, null);
        RecordingLife recorder = new RecordingLife(CONFIG.physics(), CONFIG.blueprint(), LIFESPAN);

        List<Generation> kept = evolve(recorder, 4, new ArrayList<>(), recorder);

        assertThat(kept).isEqualTo(plain);
    }

    @Test
    void notKeepingScoresAlikeAndKeepsNothingUntilToldToKeepAgain() throws InterruptedException {
        List<Generation> plain = evolve(Life.of(CONFIG.physics(), CONFIG.blueprint(), LIFESPAN), 3, null, null);
        RecordingLife recorder = new RecordingLife(CONFIG.physics(), CONFIG.blueprint(), LIFESPAN);
        recorder.keep(false);
        List<List<ReplayTrack>> taken = new ArrayList<>();

        List<Generation> scored = evolve(recorder, 3, taken, recorder);

        assertThat(scored).isEqualTo(plain);
        assertThat(taken).allSatisfy(tracks -> assertThat(tracks).containsOnlyNulls());
        recorder.keep(true);
        Generation last = scored.get(scored.size() - 1);
        for (Individual individual : last.individuals()) {
            assertThat(recorder.live(individual.genome())).isEqualTo(individual.score());
        }
        assertThat(recorder.take(last)).doesNotContainNull();
    }

    @Test
    void everyWormOfEachGenerationIsKeptPoseForPoseAsAReplayWouldSimulateIt() throws InterruptedException {
        RecordingLife recorder = new RecordingLife(CONFIG.physics(), CONFIG.blueprint(), LIFESPAN);
        List<List<ReplayTrack>> taken = new ArrayList<>();

        List<Generation> run = evolve(recorder, 3, taken, recorder);

        for (int g = 0; g < run.size(); g++) {
            List<Individual> individuals = run.get(g).individuals();
            assertThat(taken.get(g)).hasSameSizeAs(individuals);
            for (int i = 0; i < individuals.size(); i++) {
                Individual individual = individuals.get(i);
                // The elites come from the generation before, whose lives were kept too.
                ReplayTrack track = taken.get(g).get(i);
                assertThat(track).as("generation %d, individual %d", g, i).isNotNull();
                assertThat(track.genome()).isEqualTo(individual.genome());
                assertThat(track.complete()).isTrue();
                assertThat(track.finalScore()).isEqualTo(individual.score());
                assertThat(track.recordedFitness()).isEqualTo(individual.fitness());
                ReplayTrack fresh = new ReplayTrack("", individual.genome(), CONFIG.physics(), CONFIG.blueprint(),
                        LIFESPAN, individual.fitness());
                fresh.simulate();
                assertThat(track.available()).isEqualTo(fresh.available());
                for (int step : new int[] {0, 1, 299, track.available() - 1}) {
                    // The target is NaN without a follow task, which a field-by-field comparison of doubles never matches.
                    assertThat(track.frame(step)).usingRecursiveComparison().ignoringFields("targetXPx")
                            .isEqualTo(fresh.frame(step));
                    assertThat(Double.valueOf(track.frame(step).targetXPx())).isEqualTo(Double.valueOf(fresh.frame(step).targetXPx()));
                }
            }
        }
    }

    @Test
    void aKeptTrackTakesTheCaptionItIsShownWith() throws InterruptedException {
        RecordingLife recorder = new RecordingLife(CONFIG.physics(), CONFIG.blueprint(), LIFESPAN);
        List<List<ReplayTrack>> taken = new ArrayList<>();
        evolve(recorder, 1, taken, recorder);

        ReplayTrack shown = taken.get(0).get(0).as("generation 0, best", 12.5);

        assertThat(shown.frame(0).caption()).isEqualTo("generation 0, best");
        assertThat(shown.recordedFitness()).isEqualTo(12.5);
        assertThat(taken.get(0).get(0).frame(0).caption()).isEmpty();
    }

    @Test
    void aGenerationTooBigToKeepIsNotKept() {
        assertThat(RecordingLife.worthIt(CONFIG.blueprint(), 4000, 10)).isTrue();
        assertThat(RecordingLife.worthIt(CONFIG.blueprint(), 4000, 10_000)).isFalse();
        assertThat(RecordingLife.worthIt(CONFIG.blueprint(), ReplayTrack.MAX_STEPS + 1, 1)).isFalse();
    }
}
