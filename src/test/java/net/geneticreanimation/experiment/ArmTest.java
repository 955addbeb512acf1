package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.io.SettingValues;
import org.junit.jupiter.api.Test;

/** An arm: a name fit for a folder, and its changes in one line. */
class ArmTest {
    @Test
    void aNameThatIsNoFolderNameIsRefused() {
        for (String name : new String[] {"", ".hidden", "-x", "a/b", "a b", "x".repeat(65)}) {
            assertThatThrownBy(() -> new Arm(name, SettingValues.empty(), List.of())).as("'%s'", name)
                    .isInstanceOf(IllegalArgumentException.class).hasMessage("not an arm name: " + name);
        }
        assertThat(new Arm("heavy-2.b_x", SettingValues.empty(), List.of()).name()).isEqualTo("heavy-2.b_x");
    }

    @Test
    void itsChangesAreDescribedInFileOrderAndCopied() {
        List<String> changes = new ArrayList<>(List.of("gravity=100", "friction=0.5"));
        Arm arm = new Arm("heavy", SettingValues.empty(), changes);
        changes.add("lifespan=3");

        assertThat(arm.describe()).isEqualTo("gravity=100, friction=0.5");
        assertThat(new Arm("base", SettingValues.empty(), List.of()).describe()).isEqualTo("(base settings)");
    }
}
