package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.gui.View;
import net.geneticreanimation.testing.GeneticReanimation;
import org.junit.jupiter.api.Test;

/** {@code gui --show}: its names come from the registry of views. */
class GuiShowOptionTest {
    @Test
    void theHelpListsEveryViewOfTheRegistry() {
        var result = GeneticReanimation.run("gui", "--help");
        assertThat(result.exitCode()).isZero();
        assertThat(result.out().replaceAll("\\s+", " ")).contains("any of: " + View.keys());
        for (View view : View.values()) {
            assertThat(result.out()).contains(view.key());
        }
    }

    @Test
    void aWrongViewNameIsOneLineAndExitTwo() {
        var result = GeneticReanimation.run("gui", "--show", "brain,heart");
        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().strip()).doesNotContain("\n")
                .contains("--show: no view 'heart'; the views are " + View.keys());
    }
}
