package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.SettingsFile;
import org.junit.jupiter.api.Test;

/** An experiment's runs: every arm once per seed, each an ordinary run's settings in its own folder. */
class ExperimentTest {
    private static final Arm BASE = new Arm("base", SettingValues.empty(), List.of());
    private static final Arm HEAVY = new Arm("heavy", SettingValues.empty().with(Setting.GRAVITY, "600", "e:5"),
            List.of("gravity=600"));
    private static final Experiment EXPERIMENT = new Experiment(Path.of("e.properties"), SettingsFile.defaults(),
            List.of(BASE, HEAVY), new Seeds(1, 2), 3);

    @Test
    void theTasksAreArmByArmSeedBySeedEachInItsFolder() {
        assertThat(EXPERIMENT.tasks()).extracting(Experiment.Task::toString)
                .containsExactly("base/seed-1", "base/seed-2", "heavy/seed-1", "heavy/seed-2");
        assertThat(EXPERIMENT.tasks().get(3).folder(Path.of("out"))).isEqualTo(Path.of("out", "heavy", "seed-2"));
    }

    @Test
    void aTasksSettingsAreTheBaseWithItsArmsChangesItsSeedAndTheGenerations() {
        RunConfig heavy = EXPERIMENT.config(new Experiment.Task(HEAVY, 2));
        RunConfig base = EXPERIMENT.config(new Experiment.Task(BASE, 2));

        assertThat(heavy.seed()).isEqualTo(2);
        assertThat(heavy.generations()).isEqualTo(3);
        assertThat(heavy.physics()).isNotEqualTo(RunConfig.defaults().physics());
        assertThat(base.physics()).isEqualTo(RunConfig.defaults().physics());
        assertThat(base.ga()).isEqualTo(heavy.ga()).isEqualTo(RunConfig.defaults().ga());
    }

    @Test
    void itsCopiesChangeOnlyWhatTheySay() {
        Experiment trial = EXPERIMENT.withSeeds(new Seeds(7, 7)).withGenerations(1);
        assertThat(trial.tasks()).extracting(Experiment.Task::toString).containsExactly("base/seed-7", "heavy/seed-7");
        assertThat(trial.generations()).isEqualTo(1);
        assertThat(EXPERIMENT.seeds()).isEqualTo(new Seeds(1, 2));

        assertThat(EXPERIMENT.only(HEAVY).arms()).containsExactly(HEAVY);
        assertThat(EXPERIMENT.only(List.of(HEAVY, BASE)).arms()).containsExactly(HEAVY, BASE);
        assertThat(EXPERIMENT.arm("heavy")).contains(HEAVY);
        assertThat(EXPERIMENT.arm("light")).isEmpty();
    }

    @Test
    void anExperimentNeedsAnArmAndGenerationsInRange() {
        assertThatThrownBy(() -> new Experiment(Path.of("e"), SettingsFile.defaults(), List.of(), new Seeds(1, 1), 3))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("an experiment needs an arm");
        assertThatThrownBy(() -> new Experiment(Path.of("e"), SettingsFile.defaults(), List.of(BASE), new Seeds(1, 1), 0))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("generations must be in 1..10000000, was 0");
    }
}
