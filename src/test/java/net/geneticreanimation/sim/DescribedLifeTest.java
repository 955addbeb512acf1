package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Behaviour;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import org.junit.jupiter.api.Test;

/** A described life: the plain life's score exactly, the descriptors the gait measures, the same on any thread count. */
class DescribedLifeTest {
    private static final int LIFESPAN = 600;
    private static final List<Descriptor> DESCRIPTORS = List.of(Descriptor.ofKey("airborne").orElseThrow(),
            Descriptor.ofKey("turns").orElseThrow(), Descriptor.ofKey("height").orElseThrow(),
            Descriptor.ofKey("swing").orElseThrow(), Descriptor.ofKey("jump").orElseThrow());

    private static List<Genome> genomes(int count) {
        SplittableRandom random = new SplittableRandom(11);
        List<Genome> genomes = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            genomes.add(Genome.random(Blueprint.ORIGINAL.genomeLength(), random.split()));
        }
        return genomes;
    }

    @Test
    void scoresAsThePlainLifeAndDescribesWhatTheGaitMeasured() throws Exception {
        PhysicsSettings physics = SimulationFixtures.PHYSICS;
        DescribedLife life = new DescribedLife(physics, Blueprint.ORIGINAL, LIFESPAN, DESCRIPTORS);
        for (Genome genome : genomes(3)) {
            Individual described = life.live(genome);
            assertThat(described.score()).isEqualTo(Trial.evaluate(genome, physics, Blueprint.ORIGINAL, LIFESPAN));
            Trial trial = new Trial(genome, physics, Blueprint.ORIGINAL);
            Gait gait = new Gait(Blueprint.ORIGINAL.body(), Blueprint.ORIGINAL.body(), physics.joint(),
                    physics.habitat().terrain());
            while (trial.steps() < LIFESPAN && trial.advance(1) == 1) {
                gait.observe(trial.pose());
            }
            assertThat(described.behaviour().values()).containsExactly(gait.settledAirborneShare(),
                    gait.value(GaitMeasure.SETTLED_TURNS), gait.value(GaitMeasure.TRACKED_HEIGHT),
                    gait.settledLengthSwingPx(), gait.settledHighestJumpPx());
            assertThat(described.behaviour().value(2)).as("a worm lying flat").isBetween(-1.0, 20.0);
        }
        assertThat(new DescribedLife(physics, Blueprint.ORIGINAL, LIFESPAN, List.of()).live(genomes(1).get(0))
                .behaviour()).isEqualTo(Behaviour.NONE);
    }

    @Test
    void aDescribingEvaluatorGivesTheSameOnOneAndTwoThreadsAndThePlainOneNoBehaviour() throws Exception {
        PhysicsSettings physics = SimulationFixtures.PHYSICS;
        List<Genome> genomes = genomes(6);
        List<List<Individual>> results = new ArrayList<>();
        for (int threads : new int[] {1, 2}) {
            try (ParallelEvaluator evaluator = ParallelEvaluator.describing(g -> new DescribedLife(physics,
                    Blueprint.ORIGINAL, LIFESPAN, DESCRIPTORS), false, threads)) {
                results.add(evaluator.evaluateIndividuals(0, genomes, Evaluator.Progress.NONE));
            }
        }
        assertThat(results.get(1)).isEqualTo(results.get(0));
        assertThat(results.get(0)).allSatisfy(individual -> assertThat(individual.behaviour().size()).isEqualTo(5));
        try (ParallelEvaluator plain = new ParallelEvaluator(physics, Blueprint.ORIGINAL, LIFESPAN, 2)) {
            List<Individual> scored = plain.evaluateIndividuals(genomes, Evaluator.Progress.NONE);
            for (int i = 0; i < genomes.size(); i++) {
                assertThat(scored.get(i).score()).isEqualTo(results.get(0).get(i).score());
                assertThat(scored.get(i).behaviour()).isEqualTo(Behaviour.NONE);
            }
        }
    }

    @Test
    void everyDescriptorReadsItsMeasureAndADutyFactorNeedsItsFoot() {
        assertThat(Descriptor.ALL).extracting(Descriptor::key).startsWith("airborne", "turns", "height", "swing",
                "jump", "duty-1").doesNotHaveDuplicates();
        assertThat(Descriptor.ofKey("turns").orElseThrow().problemFor(net.geneticreanimation.creature.BodyDefinition.WORM))
                .isNull();
        assertThat(Descriptor.ofKey("duty-1").orElseThrow().problemFor(net.geneticreanimation.creature.BodyDefinition.WORM))
                .contains("needs a body with 1 feet");
        assertThat(Descriptor.ofKey("duty-3").orElseThrow().measure()).isEqualTo(GaitMeasure.FOOT_ON_SHARE);
        assertThat(Descriptor.ofKey("duty-3").orElseThrow().foot()).isEqualTo(2);
    }
}
