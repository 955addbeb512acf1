package net.geneticreanimation.sim;

import static net.geneticreanimation.sim.SimulationFixtures.PHYSICS;
import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Evolution with the real physics: what the GA must achieve on the original's defaults. */
class EvolutionProgressTest {
    /**
     * After 10 generations of population 10 on the original's defaults, the best worm has moved
     * at least 100 px forward: five segment lengths, where a random first-generation worm
     * moves -25 px on average (it topples and drifts back). Ten seeds gave 133 to 353 px,
     * so the threshold leaves a wide margin without accepting a worm that only twitches.
     * Along the way the maximum never decreases (elitism with exact, stable fitness).
     */
    @ParameterizedTest
    @ValueSource(longs = {1, 2, 3})
    void afterTenGenerationsTheBestWormMovesClearlyForwardAndMaxNeverDecreases(long seed) throws Exception {
        try (ParallelEvaluator evaluator = new ParallelEvaluator(PHYSICS, Blueprint.ORIGINAL, 4000, 2)) {
            Evolution evolution = new Evolution(new GeneticAlgorithm(GaSettings.ORIGINAL), evaluator, seed);
            Generation generation = evolution.first(evolution.randomPopulation(Blueprint.ORIGINAL.genomeLength()), Evaluator.Progress.NONE);
            double previousMax = generation.best().fitness();
            while (generation.number() < 9) {
                generation = evolution.next(generation, Evaluator.Progress.NONE);
                assertThat(generation.best().fitness()).isGreaterThanOrEqualTo(previousMax);
                previousMax = generation.best().fitness();
            }
            assertThat(generation.best().fitness()).isGreaterThanOrEqualTo(100.0);
            assertThat(generation.stats().failed()).isZero();
        }
    }
}
