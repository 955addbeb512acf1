package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class TournamentTest {
    @Test
    void winnerIsTheFittestOfTheDraws() {
        // Replaying the same random stream shows exactly which indices were drawn.
        List<Individual> population = TestPopulations.ranked(10, 25);
        for (long seed = 0; seed < 200; seed++) {
            int winner = new Tournament(3).selectIndex(population, new SplittableRandom(seed));
            SplittableRandom replay = new SplittableRandom(seed);
            int best = -1;
            for (int draw = 0; draw < 3; draw++) {
                best = Math.max(best, replay.nextInt(10));
            }
            assertThat(winner).isEqualTo(best);
        }
    }

    @Test
    void tieGoesToTheLaterDraw() {
        List<Individual> population = List.of(
                new Individual(TestPopulations.constant(0.1, 4), Score.of(5)),
                new Individual(TestPopulations.constant(0.2, 4), Score.of(5)));
        for (long seed = 0; seed < 100; seed++) {
            int winner = new Tournament(3).selectIndex(population, new SplittableRandom(seed));
            SplittableRandom replay = new SplittableRandom(seed);
            replay.nextInt(2);
            replay.nextInt(2);
            assertThat(winner).isEqualTo(replay.nextInt(2));
        }
    }

    @Test
    void selectionPressureOfThreeWithReplacementMatchesTheory() {
        // With replacement, the rank-k individual (k = 1..n from the worst) wins with probability
        // (k/n)^3 - ((k-1)/n)^3. Seeded; 9 degrees of freedom, critical value 27.88 at p = 0.001.
        int n = 10;
        List<Individual> population = TestPopulations.ranked(n, 25);
        Tournament tournament = new Tournament(3);
        SplittableRandom random = new SplittableRandom(42);
        long[] wins = new long[n];
        for (int i = 0; i < 100_000; i++) {
            wins[tournament.selectIndex(population, random)]++;
        }
        double[] expected = new double[n];
        for (int k = 1; k <= n; k++) {
            expected[k - 1] = Math.pow((double) k / n, 3) - Math.pow((double) (k - 1) / n, 3);
        }
        assertThat(ChiSquare.statistic(wins, expected)).isLessThan(27.88);
        assertThat(wins[n - 1]).isGreaterThan(wins[0] * 100);
    }

    @Test
    void rejectsEmptyTournaments() {
        assertThatThrownBy(() -> new Tournament(0)).isInstanceOf(IllegalArgumentException.class);
    }
}
