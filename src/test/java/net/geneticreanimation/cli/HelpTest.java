package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import net.geneticreanimation.testing.GeneticReanimation.Result;
import org.junit.jupiter.api.Test;

class HelpTest {
    @Test
    void rootHelpListsTheCommands() {
        Result help = run("--help");
        assertThat(help.exitCode()).isZero();
        assertThat(help.out()).contains("genetic-reanimation").contains("evolve").contains("replay");
    }

    @Test
    void evolveHelpShowsTheBuiltInDefaults() {
        Result help = run("evolve", "--help");
        assertThat(help.exitCode()).isZero();
        assertThat(help.out())
                .contains("--generations=N").contains("(default: 50)")
                .contains("(default: 0.7)").contains("(default: 0.01)").contains("4000)")
                .contains("--threads").contains("--from").contains("--out").contains("--config");
    }

    @Test
    void everyDeclaredSettingIsAnOptionWithItsRangeAndDefault() {
        Result help = run("evolve", "--help");
        for (net.geneticreanimation.io.Setting setting : net.geneticreanimation.io.Setting.values()) {
            assertThat(help.out()).as(setting.key()).contains("--" + setting.key() + "=" + setting.paramLabel());
        }
        assertThat(help.out()).contains("Settings: Body and brain").contains("--segments=N")
                .contains("--inputs=LIST").contains("(default: height)").contains("--sine-period=STEPS")
                .contains("--free-nodes=N");
    }

    @Test
    void versionIsTheBuildVersion() {
        Result version = run("--version");
        assertThat(version.exitCode()).isZero();
        assertThat(version.out().strip()).isEqualTo("genetic-reanimation " + Version.current());
        assertThat(Version.current()).matches("\\d+\\.\\d+\\.\\d+.*");
    }
}
