package net.geneticreanimation.io;

import net.geneticreanimation.sim.ModelVersion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.sim.ModelVersion;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SettingsFileTest {
    @TempDir
    Path dir;

    @Test
    void builtInDefaultsAreTheOriginals() {
        RunConfig defaults = RunConfig.defaults();
        assertThat(defaults.ga()).isEqualTo(GaSettings.ORIGINAL);
        assertThat(defaults.generations()).isEqualTo(50);
        assertThat(defaults.lifespan()).isEqualTo(4000);
        assertThat(defaults.physics().timeStep()).isEqualTo(1.0 / 60);
        assertThat(defaults.physics().gravity()).isEqualTo(10.0);
    }

    @Test
    void theShippedConfigFileIsWrittenFromTheDeclarations() throws Exception {
        String shipped = Files.readString(SettingsFile.DEFAULTS_FILE);
        assertThat(shipped).as("config/default.properties must be SettingsFile.defaultsText(); write it anew "
                + "after changing a declaration in Setting").isEqualTo(SettingsFile.defaultsText());
        SettingValues read = SettingsFile.read(SettingsFile.DEFAULTS_FILE);
        for (Setting setting : Setting.values()) {
            assertThat(read.get(setting).text()).as(setting.key()).isEqualTo(setting.defaultText());
        }
    }

    @Test
    void aRunFileRecordsTheModelVersion() throws Exception {
        Path file = dir.resolve("run.properties");
        Files.writeString(file, SettingsFile.format(RunConfig.defaults(), "1.2.3"));
        assertThat(SettingsFile.read(file).get(Setting.MODEL).text()).isEqualTo(ModelVersion.NEWEST.key());
        assertThat(Files.readAllLines(file).get(2)).isEqualTo("model=" + ModelVersion.NEWEST.key());
    }

    @Test
    void aFileWithoutAModelVersionIsOfTheFirstModel() throws Exception {
        Path file = dir.resolve("run.properties");
        Files.writeString(file, SettingsFile.format(RunConfig.defaults(), "1.2.3").replaceAll("(?m)^model=.*\n", ""));
        assertThat(SettingsFile.read(file).has(Setting.MODEL)).isFalse();
        assertThat(RunConfig.from(SettingsFile.readRun(file)))
                .isEqualTo(RunConfig.from(SettingsFile.defaults().with(Setting.MODEL, "1", "test")));
    }

    @Test
    void anUnknownModelVersionIsRefusedNamingBoth() throws Exception {
        Path file = dir.resolve("run.properties");
        Files.writeString(file, SettingsFile.format(RunConfig.defaults(), "9.0.0").replace("model=" + ModelVersion.NEWEST.key(), "model=7"));
        assertThatThrownBy(() -> RunConfig.from(SettingsFile.read(file)))
                .isInstanceOf(InvalidSettingException.class)
                .hasMessage(file + ":3: written for model version '7', but this program simulates model versions 1, 2, 3"
                        + " only; replay or resume it with the program version that wrote it");
    }

    @Test
    void formattedConfigReadsBackExactly() throws Exception {
        RunConfig config = RunConfig.defaults();
        Path file = dir.resolve("run.properties");
        Files.writeString(file, SettingsFile.format(config, "1.2.3"));
        assertThat(RunConfig.from(SettingsFile.read(file))).isEqualTo(config);
        assertThat(SettingsFile.read(file).version()).isEqualTo("1.2.3");
    }

    @Test
    void aPartialFileOverridesOnlyItsKeys() throws Exception {
        Path file = dir.resolve("mine.properties");
        Files.writeString(file, "# mine\n\npopulation = 20\r\nmutation-rate=0.05   \n");
        RunConfig config = RunConfig.from(SettingsFile.defaults().overriddenBy(SettingsFile.read(file)));
        assertThat(config.ga().populationSize()).isEqualTo(20);
        assertThat(config.ga().mutationRate()).isEqualTo(0.05);
        assertThat(config.lifespan()).isEqualTo(4000);
    }

    @Test
    void reportsTheLineOfAnUnknownKeyAMalformedLineAndADuplicate() throws Exception {
        Path unknown = dir.resolve("a.properties");
        Files.writeString(unknown, "population=10\npopulaton=12\n");
        assertThatThrownBy(() -> SettingsFile.read(unknown)).hasMessage(unknown + ":2: unknown setting 'populaton'");
        Path malformed = dir.resolve("b.properties");
        Files.writeString(malformed, "# ok\njust words\n");
        assertThatThrownBy(() -> SettingsFile.read(malformed)).hasMessage(malformed + ":2: expected key=value, found 'just words'");
        Path twice = dir.resolve("c.properties");
        Files.writeString(twice, "seed=1\nseed=2\n");
        assertThatThrownBy(() -> SettingsFile.read(twice)).hasMessage(twice + ":2: 'seed' is set twice");
    }

    @Test
    void reportsTheLineOfAnOutOfRangeOrMalformedValue() throws Exception {
        Path file = dir.resolve("d.properties");
        Files.writeString(file, "\ncrossover-rate=1.5\n");
        assertThatThrownBy(() -> RunConfig.from(SettingsFile.defaults().overriddenBy(SettingsFile.read(file))))
                .isInstanceOf(InvalidSettingException.class)
                .hasMessage(file + ":2: crossover-rate must be in [0.0, 1.0], was 1.5");
        Files.writeString(file, "lifespan=lots\n");
        assertThatThrownBy(() -> RunConfig.from(SettingsFile.defaults().overriddenBy(SettingsFile.read(file))))
                .hasMessage(file + ":1: lifespan must be a whole number, was 'lots'");
        Files.writeString(file, "continuous-collision=yes\n");
        assertThatThrownBy(() -> RunConfig.from(SettingsFile.defaults().overriddenBy(SettingsFile.read(file))))
                .hasMessage(file + ":1: continuous-collision must be true or false, was 'yes'");
    }
}
