package net.geneticreanimation.search;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.TreeMap;
import net.geneticreanimation.evolution.Algorithm;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Offspring;
import net.geneticreanimation.evolution.Score;
import org.junit.jupiter.api.Test;

class CmaEsBreederTest {
    private static final int GENES = 6;
    private static final int LAMBDA = 8;

    /** States kept in memory, as a run folder keeps them in files. */
    private static final class Kept implements CmaEsBreeder.States {
        final Map<Integer, CmaState> states = new TreeMap<>();

        @Override
        public void save(int generation, CmaState state) {
            states.put(generation, state);
        }

        @Override
        public CmaState load(int generation) {
            return states.get(generation);
        }
    }

    /** Fitness: minus the squared distance to (0.5, ..., 0.5), inside the gene range. */
    private static Generation evaluated(int number, List<Genome> genomes) {
        List<Individual> individuals = new ArrayList<>();
        for (Genome genome : genomes) {
            double distance = 0;
            for (int i = 0; i < genome.length(); i++) {
                distance += (genome.gene(i) - 0.5) * (genome.gene(i) - 0.5);
            }
            individuals.add(new Individual(genome, Score.of(-distance)));
        }
        return new Generation(number, individuals);
    }

    @Test
    void genesStayInRangeNoEliteIsKeptAndEachGenerationsStateIsSaved() {
        Kept kept = new Kept();
        CmaEsBreeder breeder = new CmaEsBreeder(GENES, LAMBDA, 1.5, kept);
        Generation current = evaluated(0, breeder.initialPopulation(GENES, new SplittableRandom(1)));
        double first = current.best().fitness();
        for (int g = 1; g < 30; g++) {
            Offspring offspring = breeder.breed(current, new SplittableRandom(g + 1));
            assertThat(offspring.elite()).isEmpty();
            assertThat(offspring.newcomers()).hasSize(LAMBDA);
            for (Genome genome : offspring.newcomers()) {
                for (int i = 0; i < GENES; i++) {
                    assertThat(genome.gene(i)).isBetween(-1.0, 1.0);
                }
            }
            current = evaluated(g, offspring.newcomers());
        }
        assertThat(kept.states.keySet()).hasSize(30);
        kept.states.forEach((g, state) -> assertThat(state.generation()).isEqualTo(g));
        // It closes in on the optimum inside the range: the best's squared distance shrinks twentyfold.
        assertThat(current.best().fitness()).isGreaterThan(first / 20);
    }

    @Test
    void aBreederThatReadsTheSavedStateBreedsWhatTheOneThatMadeItBreeds() {
        Kept kept = new Kept();
        CmaEsBreeder breeder = new CmaEsBreeder(GENES, LAMBDA, 0.3, kept);
        Generation current = evaluated(0, breeder.initialPopulation(GENES, new SplittableRandom(1)));
        List<Generation> generations = new ArrayList<>(List.of(current));
        for (int g = 1; g < 6; g++) {
            current = evaluated(g, breeder.breed(current, new SplittableRandom(g + 1)).newcomers());
            generations.add(current);
        }
        Offspring uninterrupted = breeder.breed(current, new SplittableRandom(99));

        CmaEsBreeder resumed = new CmaEsBreeder(GENES, LAMBDA, 0.3, kept);
        assertThat(resumed.breed(generations.get(5), new SplittableRandom(99))).isEqualTo(uninterrupted);
        assertThat(resumed.breed(generations.get(2), new SplittableRandom(4)).newcomers())
                .isEqualTo(generations.get(3).individuals().stream().map(Individual::genome).toList());
    }

    @Test
    void theBreederOfEachAlgorithmIsTheOneItNames() {
        GaSettings ga = GaSettings.builder().populationSize(8).build();
        GaSettings cma = GaSettings.builder().populationSize(8).algorithm(Algorithm.CMA_ES).build();
        assertThat(Breeders.of(ga, GENES, new Kept())).isInstanceOf(GeneticAlgorithm.class);
        assertThat(Breeders.of(cma, GENES, new Kept())).isInstanceOf(CmaEsBreeder.class);
        assertThat(cma.newcomersPerGeneration()).isEqualTo(8);
        assertThat(ga.newcomersPerGeneration()).isEqualTo(7);
    }
}
