package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** An experiment's seeds: a range read from {@code A-B} or one seed, never a typo's million runs. */
class SeedsTest {
    @Test
    void aRangeOrOneSeedIsRead() {
        assertThat(Seeds.parse("1-20")).isEqualTo(new Seeds(1, 20));
        assertThat(Seeds.parse(" 4 - 6 ")).isEqualTo(new Seeds(4, 6));
        assertThat(Seeds.parse("7")).isEqualTo(new Seeds(7, 7));
        assertThat(Seeds.parse("3-5").list()).containsExactly(3L, 4L, 5L);
        assertThat(Seeds.parse("3-5").count()).isEqualTo(3);
        assertThat(new Seeds(3, 5)).hasToString("3-5");
        assertThat(new Seeds(7, 7)).hasToString("7");
    }

    @Test
    void anythingElseIsNotSeeds() {
        for (String text : new String[] {"", "x", "5-3", "-1", "1-2-3", "1-", "1.5", "0-" + Seeds.MAX_COUNT}) {
            assertThat(Seeds.parse(text)).as("'%s'", text).isNull();
        }
        assertThat(Seeds.parse("0-" + (Seeds.MAX_COUNT - 1)).count()).isEqualTo((int) Seeds.MAX_COUNT);
    }

    @Test
    void anEmptyOrTooLongRangeIsRefused() {
        assertThatThrownBy(() -> new Seeds(5, 4)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("seeds 5-4 are not a range of 1..100000 seeds");
        assertThatThrownBy(() -> new Seeds(0, Seeds.MAX_COUNT)).isInstanceOf(IllegalArgumentException.class);
    }
}
