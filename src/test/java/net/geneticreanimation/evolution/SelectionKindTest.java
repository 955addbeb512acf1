package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class SelectionKindTest {
    private static final int DRAWS = 50_000;

    @Test
    void tournamentDrawsExactlyWhatTheOriginalsTournamentDraws() {
        List<Individual> population = TestPopulations.ranked(10, 4);
        for (long seed = 0; seed < 200; seed++) {
            assertThat(SelectionKind.TOURNAMENT.selectIndex(population, 3, new SplittableRandom(seed)))
                    .isEqualTo(new Tournament(3).selectIndex(population, new SplittableRandom(seed)));
        }
    }

    @Test
    void rouletteNeverPicksTheWorstNorAFailedOne() {
        List<Individual> population = new ArrayList<>(TestPopulations.ranked(6, 4));
        population.add(new Individual(TestPopulations.constant(0.5, 4), Score.failure()));
        SplittableRandom random = new SplittableRandom(3);
        for (int i = 0; i < 5000; i++) {
            assertThat(SelectionKind.ROULETTE.selectIndex(population, 3, random)).isBetween(1, 5);
        }
    }

    @Test
    void rouletteOfEqualFitnessOrAllFailedIsUniformOverWhatIsLeft() {
        List<Individual> equal = List.of(
                new Individual(TestPopulations.constant(0.1, 4), Score.of(7)),
                new Individual(TestPopulations.constant(0.2, 4), Score.failure()),
                new Individual(TestPopulations.constant(0.3, 4), Score.of(7)));
        List<Individual> failed = List.of(
                new Individual(TestPopulations.constant(0.1, 4), Score.failure()),
                new Individual(TestPopulations.constant(0.2, 4), Score.failure()));
        SplittableRandom random = new SplittableRandom(4);
        boolean[] seen = new boolean[3];
        for (int i = 0; i < 200; i++) {
            int pick = SelectionKind.ROULETTE.selectIndex(equal, 3, random);
            assertThat(pick).isNotEqualTo(1);
            seen[pick] = true;
            assertThat(SelectionKind.ROULETTE.selectIndex(failed, 3, random)).isBetween(0, 1);
        }
        assertThat(seen[0] && seen[2]).isTrue();
    }

    @Test
    void rankPicksTheBestMostAndEveryIndexIsInRange() {
        // Shuffled fitness: rank must follow fitness, not position.
        double[] fitness = {3, 0, 4, 1, 2};
        List<Individual> population = new ArrayList<>();
        for (double f : fitness) {
            population.add(new Individual(TestPopulations.constant(0.1, 4), Score.of(f)));
        }
        long[] counts = counts(SelectionKind.RANK, population, new SplittableRandom(9));
        // Expected share of the individual of rank r (1 = worst) is r / 15.
        double[] expected = new double[5];
        for (int i = 0; i < 5; i++) {
            expected[i] = (fitness[i] + 1) / 15.0;
        }
        // 4 degrees of freedom: critical value 18.47 at p = 0.001. Seeded.
        assertThat(ChiSquare.statistic(counts, expected)).isLessThan(18.47);
        assertThat(counts[2]).isGreaterThan(counts[0]);
    }

    @Test
    void rouletteSharesAreProportionalToFitnessAboveTheWorst() {
        double[] fitness = {10, 12, 15, 11, 20};
        List<Individual> population = new ArrayList<>();
        for (double f : fitness) {
            population.add(new Individual(TestPopulations.constant(0.1, 4), Score.of(f)));
        }
        long[] counts = counts(SelectionKind.ROULETTE, population, new SplittableRandom(10));
        // Weights 0, 2, 5, 1, 10 of 18; the worst gets none, so it is left out of the statistic.
        assertThat(counts[0]).isZero();
        long[] drawn = {counts[1], counts[2], counts[3], counts[4]};
        // 3 degrees of freedom: critical value 16.27 at p = 0.001. Seeded.
        assertThat(ChiSquare.statistic(drawn, new double[] {2 / 18.0, 5 / 18.0, 1 / 18.0, 10 / 18.0}))
                .isLessThan(16.27);
    }

    @Test
    void uniformIgnoresFitness() {
        List<Individual> population = TestPopulations.ranked(8, 4);
        long[] counts = counts(SelectionKind.UNIFORM, population, new SplittableRandom(11));
        double[] expected = new double[8];
        java.util.Arrays.fill(expected, 1 / 8.0);
        // 7 degrees of freedom: critical value 24.32 at p = 0.001. Seeded.
        assertThat(ChiSquare.statistic(counts, expected)).isLessThan(24.32);
    }

    private static long[] counts(SelectionKind kind, List<Individual> population, SplittableRandom random) {
        long[] counts = new long[population.size()];
        for (int i = 0; i < DRAWS; i++) {
            counts[kind.selectIndex(population, 3, random)]++;
        }
        return counts;
    }
}
