package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.Component;
import java.awt.Container;
import java.util.Optional;
import javax.swing.JComboBox;
import javax.swing.JTextField;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.sim.Task;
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
                .hasMessage("population field: must be in 2..100000, was 1");
    }

    @Test
    void aMalformedThreadCountIsReportedWithItsField() {
        field("threads").setText("many");

        assertThatThrownBy(panel::threads).isInstanceOf(InvalidSettingException.class)
                .hasMessage("threads field: must be a whole number in 1..1024, was 'many'");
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
        assertThat(panel.input(Setting.INPUTS).text()).isEqualTo("height");
        assertThat(field("sine-period").getText()).isEqualTo("60");
        assertThat(field("free-nodes").getText()).isEqualTo("1");
        assertThat(field("segments").getToolTipText()).contains("2..12");

        field("segments").setText("7");
        SettingInput.Choices inputs = (SettingInput.Choices) panel.input(Setting.INPUTS);
        inputs.box("contact").doClick();
        inputs.box("sine").doClick();
        inputs.box("height").doClick();

        RunConfig config = panel.config();
        assertThat(config.blueprint().body().partCount()).isEqualTo(7);
        // 7 contacts and a sine against 6 joints, plus one free node: 9 nodes.
        assertThat(config.genomeLength()).isEqualTo(81);
    }

    @Test
    void withNoInputCheckedTheInputsAreReportedByTheirField() {
        ((SettingInput.Choices) panel.input(Setting.INPUTS)).box("height").doClick();

        assertThatThrownBy(panel::config).isInstanceOf(InvalidSettingException.class)
                .hasMessage("inputs field: tick at least one of "
                        + net.geneticreanimation.base.Keyed.keys(net.geneticreanimation.creature.SensorKind.ALL));
    }

    @Test
    void theInputsKeepTheOrderOfTheRunShownAndACheckedOneComesLast() throws InvalidSettingException {
        RunConfig shown = RunConfig.from(net.geneticreanimation.io.SettingsFile.defaults()
                .with(Setting.INPUTS, "sine,height", "test"));
        panel.show(shown, 1);
        ((SettingInput.Choices) panel.input(Setting.INPUTS)).box("contact").doClick();

        assertThat(panel.input(Setting.INPUTS).text()).isEqualTo("sine,height,contact");
    }

    @Test
    void theJointIsChosenFromItsListOfNames() throws InvalidSettingException {
        javax.swing.JComboBox<?> joint = (javax.swing.JComboBox<?>) panel.input(Setting.JOINT).component();
        assertThat(java.util.stream.IntStream.range(0, joint.getItemCount()).mapToObj(i -> (Object) joint.getItemAt(i)))
                .containsExactly("original", "servo", "revolute-spring", "muscle");
        joint.setSelectedItem("servo");
        assertThat(panel.config().physics().joint().key()).isEqualTo("servo");
    }

    @Test
    void labelsGiveUnitsAndTooltipsWrapOnLabelsAndControlsAlike() {
        assertThat(SettingsPanel.label(Setting.LIFESPAN)).isEqualTo("life span (steps)");
        assertThat(SettingsPanel.label(Setting.POPULATION)).isEqualTo("population (worms)");
        String tip = panel.input(Setting.INPUTS).component().getToolTipText();
        assertThat(tip).startsWith("<html><body style='width: " + SettingsPanel.TOOLTIP_WIDTH_PX + "px'>")
                .contains("What the brain senses").contains("--inputs");
        javax.swing.JLabel label = WindowScenarios.all(panel, javax.swing.JLabel.class).stream()
                .filter(l -> l.getText().equals("inputs")).findFirst().orElseThrow();
        assertThat(label.getToolTipText()).isEqualTo(tip);
    }

    private static JComboBox<?> list(Container container, String name) {
        for (Component c : container.getComponents()) {
            if (c instanceof JComboBox<?> box && name.equals(box.getName())) {
                return box;
            }
            if (c instanceof Container child) {
                JComboBox<?> found = list(child, name);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }

    @Test
    void theTaskListOffersEveryTaskAndTheChosenOneIsTheRunsWithItsGround() throws InvalidSettingException {
        JComboBox<?> tasks = list(panel, Setting.TASK.key());
        assertThat(tasks).as("the task list").isNotNull();
        assertThat(java.util.stream.IntStream.range(0, tasks.getItemCount()).mapToObj(i -> String.valueOf(tasks.getItemAt(i))))
                .containsExactlyElementsOf(Task.ALL.stream().map(Task::key).toList());
        tasks.setSelectedItem("jump");
        assertThat(panel.config().physics().task()).isEqualTo(Task.JUMP);
        // The window has no terrain field: climb gets its own ground, as evolve --task climb does.
        tasks.setSelectedItem("climb");
        RunConfig climb = panel.config();
        assertThat(climb.physics().task()).isEqualTo(Task.CLIMB);
        assertThat(climb.physics().habitat().terrain().name()).isEqualTo("steps-up");
        tasks.setSelectedItem("distance");
        assertThat(panel.config()).isEqualTo(RunConfig.defaults());
    }

    @Test
    void aFollowPeriodOfNoStepsNeverReachesTheWindow() {
        // follow-period has no field: a settings file holding 0 is refused before any window or run sees it.
        assertThat(Setting.FOLLOW_PERIOD.inWindow()).isFalse();
        assertThatThrownBy(() -> RunConfig.from(SettingsFile.defaults().with(Setting.FOLLOW_PERIOD, "0", "run.properties")))
                .isInstanceOf(InvalidSettingException.class)
                .hasMessage("run.properties: follow-period must be in 1..10000000, was 0");
    }
}
