package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.Optional;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The settings panel follows the body chosen: what does not apply to it is disabled and says
 * why, the joint shows the body's own drives, segments is the worm's alone, evolve-body is a
 * check box, and settings with no field are said. No display needed.
 */
class SettingsBodyRulesTest {
    private final SettingsPanel panel = new SettingsPanel(RunConfig.defaults(), 1, Optional.empty());

    @TempDir
    Path temp;

    private void choose(String body) {
        ((JComboBox<?>) panel.input(Setting.BODY).component()).setSelectedItem(body);
    }

    private static String tooltip(JComponent c) {
        return c.getToolTipText();
    }

    @Test
    void forTheWormEveryFieldAppliesAndSegmentsIsEditable() {
        assertThat(panel.input(Setting.SEGMENTS).editable()).isTrue();
        assertThat(panel.input(Setting.JOINT).editable()).isTrue();
        assertThat(panel.whyNotApplying(Setting.SEGMENTS)).isNull();
        assertThat(tooltip(panel.input(Setting.SEGMENTS).component())).contains("Segments of the worm");
    }

    @Test
    void forTheQuadrupedSegmentsAndJointAreDisabledAndSayWhy() throws InvalidSettingException {
        choose("quadruped");

        assertThat(panel.input(Setting.SEGMENTS).editable()).isFalse();
        assertThat(panel.whyNotApplying(Setting.SEGMENTS)).contains("worm alone").contains("quadruped");
        assertThat(tooltip(panel.input(Setting.SEGMENTS).component())).contains("Does not apply")
                .contains("worm alone");
        assertThat(panel.input(Setting.JOINT).editable()).isFalse();
        String drives = String.join(", ", BodyRules.driveNames(BodyFile.shipped("quadruped")));
        assertThat(panel.whyNotApplying(Setting.JOINT)).contains("names its own drive").contains(drives);
        assertThat(((SettingInput.Choice) panel.input(Setting.JOINT)).shown()).isEqualTo(drives + " (the body's own)");
        // A segments value the quadruped would refuse is not carried into its run.
        ((javax.swing.JTextField) panel.input(Setting.SEGMENTS).component()).setText("200");
        RunConfig config = panel.config();
        assertThat(config.blueprint().body()).isEqualTo(BodyFile.shipped("quadruped"));
        assertThat(config.physics().joint()).isEqualTo(RunConfig.defaults().physics().joint());
    }

    @Test
    void backToTheWormTheFieldsApplyAgainAndTheJointShowsItsValue() {
        choose("quadruped");
        choose("worm");

        assertThat(panel.input(Setting.SEGMENTS).editable()).isTrue();
        assertThat(panel.input(Setting.JOINT).editable()).isTrue();
        assertThat(((SettingInput.Choice) panel.input(Setting.JOINT)).shown())
                .isEqualTo(RunConfig.defaults().physics().joint().key());
    }

    @Test
    void aRunningRunKeepsEveryFieldReadOnlyAndTheRulesHoldAfter() {
        choose("quadruped");
        panel.setEditable(false);
        assertThat(panel.input(Setting.LIFESPAN).editable()).isFalse();
        panel.setEditable(true);
        assertThat(panel.input(Setting.LIFESPAN).editable()).isTrue();
        assertThat(panel.input(Setting.SEGMENTS).editable()).isFalse();
    }

    @Test
    void thePopulationIsLabelledWithTheBodysPlural() {
        assertThat(BodyRules.populationLabel(BodyFile.shipped("worm"))).isEqualTo("population (worms)");
        assertThat(BodyRules.populationLabel(BodyFile.shipped("quadruped"))).isEqualTo("population (animals)");
    }

    @Test
    void evolveBodyIsACheckBoxThatGivesTrueOrFalse() throws InvalidSettingException {
        JComponent box = panel.input(Setting.EVOLVE_BODY).component();
        assertThat(box).isInstanceOf(JCheckBox.class);
        assertThat(panel.config().blueprint().evolvesBody()).isFalse();
        ((JCheckBox) box).setSelected(true);
        assertThat(panel.input(Setting.EVOLVE_BODY).text()).isEqualTo("true");
        assertThat(panel.config().blueprint().evolvesBody()).isTrue();
    }

    @Test
    void settingsWithNoFieldThatTheRunCarriesAreSaid() throws InvalidSettingException {
        RunConfig bristly = RunConfig.from(RunConfig.defaults().toSettingValues("test").with(Setting.SETAE, "10",
                "test"));
        panel.show(bristly, 1);

        assertThat(panel.originNote()).contains("setae=10");
        panel.show(RunConfig.defaults(), 1);
        assertThat(panel.originNote()).doesNotContain("setae");
    }

    @Test
    void aMissingBodyFileIsReportedUnderTheBodyFieldAndNamedOnce() {
        choose(temp.resolve("nowhere.body").toString());

        assertThatThrownBy(panel::config).isInstanceOf(InvalidSettingException.class)
                .hasMessageStartingWith("body field: ").hasMessageContaining("nowhere.body");
        choose("worm");
        ((javax.swing.JTextField) panel.input(Setting.GENERATIONS).component()).setText("0");
        assertThatThrownBy(panel::config).hasMessageStartingWith("generations field: must be");
    }
}
