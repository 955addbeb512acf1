package net.geneticreanimation.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** The GA settings' builder starts from the original's defaults: one setting given, the rest are the defaults. */
class GaSettingsBuilderTest {
    @Test
    void oneSettingGivenTheRestAreTheDefaults() {
        GaSettings settings = GaSettings.builder().mutationRate(0.3).build();

        assertThat(settings.mutationRate()).isEqualTo(0.3);
        assertThat(settings.populationSize()).isEqualTo(10);
        assertThat(settings.crossoverRate()).isEqualTo(0.7);
        assertThat(settings.tournamentSize()).isEqualTo(3);
        assertThat(settings.eliteCount()).isEqualTo(1);
        assertThat(settings.selection()).isEqualTo(SelectionKind.TOURNAMENT);
        assertThat(settings.crossover()).isEqualTo(CrossoverKind.ONE_POINT);
        assertThat(settings.mutation()).isEqualTo(MutationKind.UNIFORM);
        assertThat(settings.algorithm()).isEqualTo(Algorithm.GA);
        assertThat(settings).isEqualTo(GaSettings.ORIGINAL.toBuilder().mutationRate(0.3).build());
        assertThat(GaSettings.builder().build()).isEqualTo(GaSettings.ORIGINAL);
    }

    @Test
    void theBuilderChecksWhatItBuildsAndACopyKeepsTheRest() {
        assertThatThrownBy(() -> GaSettings.builder().populationSize(4).eliteCount(5).build())
                .isInstanceOf(IllegalArgumentException.class);

        GaSettings cma = GaSettings.builder().algorithm(Algorithm.CMA_ES).cmaSigma(0.5).build();
        GaSettings smaller = cma.withPopulation(6);
        assertThat(smaller.populationSize()).isEqualTo(6);
        assertThat(smaller.algorithm()).isEqualTo(Algorithm.CMA_ES);
        assertThat(smaller.cmaSigma()).isEqualTo(0.5);
        assertThat(GaSettings.builder().eliteCount(2).build().withPopulation(2).eliteCount()).isEqualTo(2);
    }
}
