package net.geneticreanimation.sim;

import static net.geneticreanimation.sim.SimulationFixtures.PHYSICS;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import org.junit.jupiter.api.Test;

class ParallelEvaluatorTest {
    @Test
    void scoresAreIdenticalForOneTwoAndFourThreadsAndInInputOrder() throws Exception {
        List<Genome> genomes = SimulationFixtures.randomGenomes(12, 99);
        List<Score> one;
        try (ParallelEvaluator evaluator = new ParallelEvaluator(PHYSICS, Blueprint.ORIGINAL, 1200, 1)) {
            one = evaluator.evaluate(genomes, Evaluator.Progress.NONE);
        }
        for (int threads : new int[] {2, 4}) {
            try (ParallelEvaluator evaluator = new ParallelEvaluator(PHYSICS, Blueprint.ORIGINAL, 1200, threads)) {
                assertThat(evaluator.evaluate(genomes, Evaluator.Progress.NONE)).isEqualTo(one);
            }
        }
        assertThat(one.get(5)).isEqualTo(Trial.evaluate(genomes.get(5), PHYSICS, Blueprint.ORIGINAL, 1200));
    }

    @Test
    void reportsProgressForEveryEvaluation() throws Exception {
        AtomicInteger highest = new AtomicInteger();
        try (ParallelEvaluator evaluator = new ParallelEvaluator(PHYSICS, Blueprint.ORIGINAL, 50, 2)) {
            evaluator.evaluate(SimulationFixtures.randomGenomes(7, 1), done -> highest.accumulateAndGet(done, Math::max));
        }
        assertThat(highest.get()).isEqualTo(7);
    }

    @Test
    void rejectsNonsenseThreadCountsAndLifeSpans() {
        assertThatThrownBy(() -> new ParallelEvaluator(PHYSICS, Blueprint.ORIGINAL, 100, 0)).hasMessageContaining("threads");
        assertThatThrownBy(() -> new ParallelEvaluator(PHYSICS, Blueprint.ORIGINAL, 0, 1)).hasMessageContaining("life span");
    }
}
