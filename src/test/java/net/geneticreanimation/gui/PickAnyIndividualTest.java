package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Any individual of a generation, not only its best, is picked and replayed exactly: its
 * replay reaches the fitness its generation file records, bit for bit, for a worm and for a
 * quadruped whose body evolves; and what Save genome and Record GIF act on is that individual.
 * No display: the model with a hand-stepped clock, replays simulated as they are chosen.
 */
class PickAnyIndividualTest {
    @TempDir
    static Path runs;
    private static RunHistory worm;
    private static RunHistory quadruped;

    @BeforeAll
    static void evolve() throws Exception {
        worm = RunHistory.read(SmallRuns.run(SmallRuns.settings("seed=5", "population=8", "generations=2",
                "lifespan=400"), runs.resolve("worm")));
        quadruped = RunHistory.read(SmallRuns.run(SmallRuns.settings("body=quadruped", "evolve-body=true", "seed=6",
                "population=8", "generations=2", "lifespan=400"), runs.resolve("quadruped")));
    }

    @Test
    void everyIndividualOfAWormsGenerationReplaysToItsRecordedFitness() {
        everyIndividualReplaysExactly(worm);
    }

    @Test
    void everyIndividualOfAnEvolvingQuadrupedsGenerationReplaysToItsRecordedFitness() {
        everyIndividualReplaysExactly(quadruped);
    }

    private static void everyIndividualReplaysExactly(RunHistory history) {
        HandSteppedModel hand = new HandSteppedModel();
        ViewerModel model = hand.model;
        model.open(history);
        Generation last = model.generations().get(model.generations().size() - 1);
        PopulationRanks ranks = PopulationRanks.of(last);
        int nonBest = 0;
        for (int i = 0; i < last.individuals().size(); i++) {
            model.chooseIndividual(last.number(), i);

            assertThat(model.replayedIndividual()).isEqualTo(i);
            assertThat(model.followsNewest()).as("picking stops following").isFalse();
            Replayable replayed = model.replayed();
            assertThat(replayed.genome()).isEqualTo(last.individuals().get(i).genome());
            assertThat(replayed.caption()).contains(i == last.bestIndex() ? "best"
                    : "rank " + (ranks.rankOf(i) + 1) + " of " + last.individuals().size());
            ReplayTrack track = model.player().track();
            assertThat(track.complete()).isTrue();
            double recorded = last.individuals().get(i).fitness();
            assertThat(Double.compare(track.finalScore().fitness(), recorded)).as("individual %d: %s vs %s", i,
                    track.finalScore().fitness(), recorded).isZero();
            assertThat(PictureActions.gifName(replayed)).contains("generation-" + last.number());
            if (i != last.bestIndex()) {
                nonBest++;
            }
        }
        assertThat(nonBest).isEqualTo(last.individuals().size() - 1);
    }

    @Test
    void withTheWholeGenerationShownThePickedOneIsOnTopAndTheBestAmongTheOthers() {
        HandSteppedModel hand = new HandSteppedModel();
        ViewerModel model = hand.model;
        model.open(worm);
        Generation last = model.generations().get(model.generations().size() - 1);
        int picked = last.bestIndex() == 0 ? 1 : 0;
        model.setShown(View.WHOLE_GENERATION, true);
        model.chooseIndividual(last.number(), picked);

        java.util.Set<Integer> others = new java.util.TreeSet<>();
        for (int k = 0; k < last.individuals().size() - 1; k++) {
            others.add(model.companionIndividual(k));
        }
        assertThat(others).doesNotContain(picked).contains(last.bestIndex()).hasSize(last.individuals().size() - 1);
        assertThat(model.player().companionFrames()).hasSize(last.individuals().size() - 1);
    }
}
