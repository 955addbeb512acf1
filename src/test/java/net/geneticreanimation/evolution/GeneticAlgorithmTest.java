package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class GeneticAlgorithmTest {
    private static Generation ranked(int size) {
        return new Generation(0, TestPopulations.ranked(size, 25));
    }

    @Test
    void defaultsMakeOneEliteEightChildrenAndOneCopy() {
        assertThat(GeneticAlgorithm.crossoverChildren(10, 0.7, 1)).isEqualTo(8);
        Offspring offspring = new GeneticAlgorithm(GaSettings.ORIGINAL).breed(ranked(10), new SplittableRandom(1));
        assertThat(offspring.elite()).hasSize(1);
        assertThat(offspring.newcomers()).hasSize(9);
    }

    @Test
    void crossoverSlotsCountInPairsAndNeverOvershootThePopulation() {
        assertThat(GeneticAlgorithm.crossoverChildren(10, 0.0, 1)).isZero();
        assertThat(GeneticAlgorithm.crossoverChildren(10, 0.1, 1)).isEqualTo(2);
        assertThat(GeneticAlgorithm.crossoverChildren(10, 0.5, 1)).isEqualTo(6);
        assertThat(GeneticAlgorithm.crossoverChildren(10, 1.0, 1)).isEqualTo(9);
        assertThat(GeneticAlgorithm.crossoverChildren(7, 1.0, 0)).isEqualTo(7);
    }

    @Test
    void eliteIsTheFittestWithItsScoreAndIsNeverMutated() {
        GaSettings everythingMutates = GaSettings.builder().mutationRate(1.0).build();
        Generation parents = ranked(10);
        Offspring offspring = new GeneticAlgorithm(everythingMutates).breed(parents, new SplittableRandom(2));
        assertThat(offspring.elite()).containsExactly(parents.individuals().get(9));
        for (Genome newcomer : offspring.newcomers()) {
            for (Individual parent : parents.individuals()) {
                assertThat(newcomer).isNotEqualTo(parent.genome());
            }
        }
    }

    @Test
    void everyOperatorKindBreedsAFullPopulationTheSameWayTwiceAndUniformSelectionIgnoresTheElite() {
        Generation parents = ranked(10);
        for (SelectionKind selection : SelectionKind.values()) {
            for (CrossoverKind crossover : CrossoverKind.values()) {
                for (MutationKind mutation : MutationKind.values()) {
                    GaSettings settings = GaSettings.builder().mutationRate(0.2).selection(selection)
                            .crossover(crossover).mutation(mutation).mutationSigma(0.3).build();
                    Offspring once = new GeneticAlgorithm(settings).breed(parents, new SplittableRandom(4));
                    Offspring again = new GeneticAlgorithm(settings).breed(parents, new SplittableRandom(4));
                    assertThat(once).isEqualTo(again);
                    assertThat(once.size()).isEqualTo(10);
                    assertThat(once.elite()).containsExactly(parents.individuals().get(9));
                }
            }
        }
    }

    @Test
    void theDefaultOperatorsAreTheOriginals() {
        GaSettings original = GaSettings.builder().build();
        assertThat(original).isEqualTo(GaSettings.ORIGINAL);
        assertThat(original.selection()).isEqualTo(SelectionKind.TOURNAMENT);
        assertThat(original.crossover()).isEqualTo(CrossoverKind.ONE_POINT);
        assertThat(original.mutation()).isEqualTo(MutationKind.UNIFORM);
    }

    @Test
    void withoutCrossoverOrMutationNewcomersAreCopiesOfParents() {
        GaSettings copiesOnly = GaSettings.builder().crossoverRate(0.0).mutationRate(0.0).build();
        Generation parents = ranked(10);
        List<Genome> parentGenomes = parents.individuals().stream().map(Individual::genome).toList();
        Offspring offspring = new GeneticAlgorithm(copiesOnly).breed(parents, new SplittableRandom(3));
        assertThat(parentGenomes).containsAll(offspring.newcomers());
    }

    @Test
    void eliteOfSeveralIsOrderedByFitnessWithTiesInPopulationOrder() {
        List<Individual> population = List.of(
                new Individual(TestPopulations.constant(0.1, 4), Score.of(1)),
                new Individual(TestPopulations.constant(0.2, 4), Score.of(3)),
                new Individual(TestPopulations.constant(0.3, 4), Score.of(3)),
                new Individual(TestPopulations.constant(0.4, 4), Score.failure()));
        assertThat(GeneticAlgorithm.elite(population, 3))
                .containsExactly(population.get(1), population.get(2), population.get(0));
    }

    @Test
    void theSameGeneratorGivesTheSameOffspring() {
        GeneticAlgorithm algorithm = new GeneticAlgorithm(GaSettings.ORIGINAL);
        Offspring a = algorithm.breed(ranked(10), RunRandom.forGeneration(9, 4));
        Offspring b = algorithm.breed(ranked(10), RunRandom.forGeneration(9, 4));
        Offspring c = algorithm.breed(ranked(10), RunRandom.forGeneration(9, 5));
        assertThat(a).isEqualTo(b);
        assertThat(a.newcomers()).isNotEqualTo(c.newcomers());
    }

    @Test
    void initialPopulationIsUniformInRangeAndSeeded() {
        GeneticAlgorithm algorithm = new GeneticAlgorithm(GaSettings.ORIGINAL);
        List<Genome> a = algorithm.initialPopulation(25, RunRandom.forGeneration(1, 0));
        assertThat(a).hasSize(10).doesNotHaveDuplicates();
        assertThat(a).isEqualTo(algorithm.initialPopulation(25, RunRandom.forGeneration(1, 0)));
        assertThat(a).isNotEqualTo(algorithm.initialPopulation(25, RunRandom.forGeneration(2, 0)));
        a.forEach(g -> java.util.Arrays.stream(g.genes()).forEach(w -> assertThat(w).isBetween(-1.0, 1.0)));
    }

    @Test
    void generationRandomnessDependsOnSeedAndNumberOnly() {
        assertThat(RunRandom.forGeneration(5, 3).nextLong()).isEqualTo(RunRandom.forGeneration(5, 3).nextLong());
        assertThat(RunRandom.forGeneration(5, 3).nextLong()).isNotEqualTo(RunRandom.forGeneration(5, 4).nextLong());
        assertThat(RunRandom.forGeneration(5, 3).nextLong()).isNotEqualTo(RunRandom.forGeneration(6, 3).nextLong());
    }
}
