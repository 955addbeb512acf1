package net.geneticreanimation.base;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;

/** A setting's declaration checks values against its own range, in the settings' words. */
class ParameterTest {
    private static final Parameter RATE = Parameter.decimal("some-rate", 0, 1, "0.5", "RATE", "A rate.");
    private static final Parameter COUNT = Parameter.whole("some-count", 2, 12, "5", "N", "A count.")
            .labelled("count (parts)");

    @Test
    void aValueInRangeIsKeptAndOneOutsideIsRefusedInTheSettingsWords() {
        assertThat(RATE.check(0.25)).isEqualTo(0.25);
        assertThat(COUNT.check(12)).isEqualTo(12);
        assertThatThrownBy(() -> RATE.check(1.5)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("some-rate must be in [0.0, 1.0], was 1.5");
        assertThatThrownBy(() -> RATE.check(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> COUNT.check(1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("some-count must be in 2..12, was 1");
    }

    @Test
    void theDefaultMustBeInRangeAndTheLabelIsTheKeyInWordsUnlessGiven() {
        assertThatThrownBy(() -> Parameter.whole("bad", 1, 3, "4", "N", "Bad."))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("bad: the default 4 is out of its range");
        assertThatThrownBy(() -> Parameter.whole("half", 1, 3, "1.5", "N", "Half."))
                .isInstanceOf(IllegalArgumentException.class);
        assertThat(RATE.label()).isEqualTo("some rate");
        assertThat(COUNT.label()).isEqualTo("count (parts)");
        assertThat(RATE.defaultDecimal()).isEqualTo(0.5);
        assertThat(COUNT.defaultWhole()).isEqualTo(5);
        assertThat(COUNT.numbers().text()).isEqualTo("2..12");
    }

    @Test
    void aTypedSettingHasNoRangeToCheck() {
        Parameter flag = Parameter.typed("some-flag", "false", "BOOLEAN", "A flag.");
        assertThat(flag.range()).isNull();
        assertThatThrownBy(() -> flag.check(1)).isInstanceOf(IllegalStateException.class);
    }

    @Test
    void aRefusalNamesTheSettingsItInvolvesInOrderAndARecordThrowsItsReason() {
        Refusal refusal = Refusal.of("some-count must be at most some-rate", COUNT, RATE);
        assertThat(refusal.involved()).isEqualTo(List.of("some-count", "some-rate"));
        assertThatThrownBy(() -> Refusal.check(Optional.of(refusal))).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("some-count must be at most some-rate");
        Refusal.check(Optional.empty());
        assertThatThrownBy(() -> new Refusal("nothing", List.of())).isInstanceOf(IllegalArgumentException.class);
    }
}
