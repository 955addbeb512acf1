package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.Component;
import java.awt.Container;
import java.util.Optional;
import javax.swing.JTextField;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import org.junit.jupiter.api.Test;

/** The settings fields as the window reads them; the panel needs no display. */
class SettingsPanelTest {
    private final SettingsPanel panel = new SettingsPanel(RunConfig.defaults(), 2, Optional.empty());

    private JTextField field(String name) {
        return find(panel, name);
    }

    private static JTextField find(Container container, String name) {
        for (Component c : container.getComponents()) {
            if (c instanceof JTextField text && name.equals(text.getName())) {
                return text;
            }
            if (c instanceof Container child) {
                JTextField found = find(child, name);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }

    @Test
    void theFieldsStartWithTheDefaultsAndGiveThemBack() throws InvalidSettingException {
        assertThat(field("population").getText()).isEqualTo("10");
        assertThat(field("lifespan").getText()).isEqualTo("4000");

        assertThat(panel.config()).isEqualTo(RunConfig.defaults());
        assertThat(panel.threads()).isEqualTo(2);
    }

    @Test
    void anEditedFieldChangesTheConfigAndNothingElse() throws InvalidSettingException {
        field("seed").setText(" 42 ");
        field("mutation-rate").setText("0.05");

        RunConfig config = panel.config();

        assertThat(config.seed()).isEqualTo(42);
        assertThat(config.ga().mutationRate()).isEqualTo(0.05);
        assertThat(config.physics()).isEqualTo(RunConfig.defaults().physics());
        assertThat(config.ga().tournamentSize()).isEqualTo(RunConfig.defaults().ga().tournamentSize());
    }

    @Test
    void anOutOfRangeValueIsReportedWithItsField() {
        field("population").setText("1");

        assertThatThrownBy(panel::config).isInstanceOf(InvalidSettingException.class)
                .hasMessage("population field: population must be in 2..100000, was 1");
    }

    @Test
    void aMalformedThreadCountIsReportedWithItsField() {
        field("threads").setText("many");

        assertThatThrownBy(panel::threads).isInstanceOf(InvalidSettingException.class)
                .hasMessage("threads field: threads must be a whole number in 1..1024, was 'many'");
    }

    @Test
    void aStartingPopulationFixesThePopulationField() throws InvalidSettingException {
        panel.fixPopulation(7);

        assertThat(field("population").isEditable()).isFalse();
        assertThat(panel.config().ga().populationSize()).isEqualTo(7);
    }

    @Test
    void theBodyAndBrainSettingsHaveFieldsThatARunTakes() throws InvalidSettingException {
        assertThat(field("segments").getText()).isEqualTo("5");
        assertThat(field("inputs").getText()).isEqualTo("height");
        assertThat(field("sine-period").getText()).isEqualTo("60");
        assertThat(field("free-nodes").getText()).isEqualTo("1");
        assertThat(field("segments").getToolTipText()).contains("2..12");

        field("segments").setText("7");
        field("inputs").setText("contact, sine");

        RunConfig config = panel.config();
        assertThat(config.blueprint().body().segments()).isEqualTo(7);
        // 7 contacts and a sine against 6 joints, plus one free node: 9 nodes.
        assertThat(config.genomeLength()).isEqualTo(81);
    }

    @Test
    void aBadInputListIsReportedByItsField() {
        field("inputs").setText("height,smell");

        assertThatThrownBy(panel::config).isInstanceOf(InvalidSettingException.class)
                .hasMessage("inputs field: inputs must list names from height, angles, contact, heading, sine, "
                        + "separated by commas; 'smell' is none of them");
    }
}
