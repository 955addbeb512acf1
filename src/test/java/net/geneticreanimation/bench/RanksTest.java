package net.geneticreanimation.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class RanksTest {
    @Test
    void sameOrderCorrelatesPerfectly() {
        assertThat(Ranks.spearman(new double[] {1, 5, 2, 9}, new double[] {10, 50, 20, 90})).isEqualTo(1.0);
    }

    @Test
    void reversedOrderCorrelatesNegatively() {
        assertThat(Ranks.spearman(new double[] {1, 2, 3}, new double[] {3, 2, 1})).isCloseTo(-1.0, within(1e-12));
    }

    @Test
    void tiesShareTheMeanOfTheirRanks() {
        assertThat(Ranks.ranks(new double[] {7, 3, 7, 1})).containsExactly(3.5, 2, 3.5, 1);
    }
}
