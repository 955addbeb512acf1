package net.geneticreanimation.sim;

import static net.geneticreanimation.sim.SimulationFixtures.PHYSICS;
import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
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
     * With the revolute servo, after 10 generations of population 10, the best worm has moved
     * at least 100 px forward: five segment lengths, where a random first-generation worm
     * moves -25 px on average (it topples and drifts back). Ten seeds gave 133 to 353 px,
     * so the threshold leaves a wide margin without accepting a worm that only twitches.
     * Along the way the maximum never decreases (elitism with exact, stable fitness).
     */
    @ParameterizedTest
    @ValueSource(longs = {1, 2, 3})
    void withTheServoTheBestWormMovesClearlyForwardAfterTenGenerations(long seed) throws Exception {
        Run run = tenGenerations(JointMechanismTest.physics(JointKind.SERVO, PHYSICS.gravity()), seed);
        assertThat(run.lastBest()).isGreaterThanOrEqualTo(100.0);
    }

    /**
     * With the original's joint (the default) worms move far less, as in the 2009 program
     * (its median best of 12 seeds after 10 generations: 81 px; here 38 px, see docs/results.md),
     * but evolution still finds forward movers: seeds 1 to 3 go from a best of -12, -14 and
     * -18 px in generation 0 to 120, 172 and 13 px in generation 9.
     */
    @ParameterizedTest
    @ValueSource(longs = {1, 2, 3})
    void withTheOriginalJointTheBestWormImprovesAndMovesForwardInTenGenerations(long seed) throws Exception {
        Run run = tenGenerations(PHYSICS, seed);
        assertThat(run.lastBest()).isGreaterThan(run.firstBest() + 20).isGreaterThan(0);
    }

    /** The best fitness of generations 0 and 9. */
    private record Run(double firstBest, double lastBest) {
    }

    /** Ten generations of the original's GA, checking on the way that the maximum never decreases. */
    private static Run tenGenerations(PhysicsSettings physics, long seed) throws Exception {
        try (ParallelEvaluator evaluator = new ParallelEvaluator(physics, Blueprint.ORIGINAL.forJoint(physics.joint()), 4000, 2)) {
            Evolution evolution = new Evolution(new GeneticAlgorithm(GaSettings.ORIGINAL), evaluator, seed);
            Generation generation = evolution.first(evolution.randomPopulation(Blueprint.ORIGINAL.genomeLength()), Evaluator.Progress.NONE);
            double firstBest = generation.best().fitness();
            double previousMax = firstBest;
            while (generation.number() < 9) {
                generation = evolution.next(generation, Evaluator.Progress.NONE);
                assertThat(generation.best().fitness()).isGreaterThanOrEqualTo(previousMax);
                previousMax = generation.best().fitness();
            }
            assertThat(generation.stats().failed()).isZero();
            return new Run(firstBest, generation.best().fitness());
        }
    }
}
