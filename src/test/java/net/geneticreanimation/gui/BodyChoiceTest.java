package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Optional;
import java.util.stream.IntStream;
import javax.swing.JComboBox;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import org.junit.jupiter.api.Test;

/** The settings' body list: the shipped bodies by name, a run's own body kept whole; no display needed. */
class BodyChoiceTest {
    /** A body of a file of its own: a torso, a head joined by muscles, a turned tail joined by a servo. */
    private static final String THREE = "three: part torso 60 12 -250 150; part head 20 10 -205 150; "
            + "part tail 30 8 -296 162 angle 0.5; joint neck torso head -217.5 150 drive muscle; "
            + "joint hip torso tail -282 154 drive servo; track head";

    private static JComboBox<?> list(SettingsPanel panel) {
        return (JComboBox<?>) panel.input(Setting.BODY).component();
    }

    private static Object[] items(JComboBox<?> list) {
        return IntStream.range(0, list.getItemCount()).mapToObj(i -> (Object) list.getItemAt(i)).toArray();
    }

    @Test
    void theShippedBodiesAreListedAndTheWormIsChosen() throws InvalidSettingException {
        SettingsPanel panel = new SettingsPanel(RunConfig.defaults(), 1, Optional.empty());

        assertThat(items(list(panel))).containsExactly(BodyFile.SHIPPED.toArray());
        assertThat(panel.input(Setting.BODY).text()).isEqualTo("worm");
        assertThat(panel.config()).isEqualTo(RunConfig.defaults());
    }

    @Test
    void aChosenBodyIsTheRunsBody() throws InvalidSettingException {
        SettingsPanel panel = new SettingsPanel(RunConfig.defaults(), 1, Optional.empty());

        list(panel).setSelectedItem("snake-12");

        RunConfig config = panel.config();
        assertThat(config.blueprint().body()).isEqualTo(BodyFile.shipped("snake-12"));
        // Shown again (a finished run's settings), it is listed by its name.
        panel.show(config, 1);
        assertThat(list(panel).getSelectedItem()).isEqualTo("snake-12");
        assertThat(items(list(panel))).hasSize(BodyFile.SHIPPED.size());
    }

    @Test
    void aRunsOwnBodyShowsByItsNameAndGivesItselfBack() throws InvalidSettingException {
        RunConfig own = RunConfig.from(RunConfig.defaults().toSettingValues("test").with(Setting.BODY, THREE, "test"));
        SettingsPanel panel = new SettingsPanel(own, 1, Optional.empty());

        assertThat(list(panel).getSelectedItem()).isEqualTo("three (this run's)");
        assertThat(panel.config()).isEqualTo(own);
        // Showing another run's settings forgets it.
        panel.show(RunConfig.defaults(), 1);
        assertThat(items(list(panel))).containsExactly(BodyFile.SHIPPED.toArray());
        assertThat(panel.config()).isEqualTo(RunConfig.defaults());
    }
}
