package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.creature.BodyDefinition;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The worm is body=worm by name: a body file called worm.body is the body it holds. */
class WormNamedBodyTest {
    @TempDir
    Path dir;

    private RunConfig config(String body, String segments) throws InvalidSettingException {
        SettingValues values = SettingsFile.defaults().with(Setting.BODY, body, "--body");
        return RunConfig.from(segments == null ? values : values.with(Setting.SEGMENTS, segments, "--segments"));
    }

    @Test
    void aWormBodyFileOfSevenPartsIsSevenParts() throws IOException, InvalidSettingException {
        Path file = Files.writeString(dir.resolve("worm.body"), BodyFile.format(BodyDefinition.chain(7)));

        assertThat(config(file.toString(), null).blueprint().body()).isEqualTo(BodyDefinition.chain(7));
        assertThatThrownBy(() -> config(file.toString(), "9")).isInstanceOf(InvalidSettingException.class)
                .hasMessage("--segments: segments applies to body=worm only; body " + file + " has its own parts");
    }

    @Test
    void theBuiltInWormTakesItsSegmentsAndARunOfAWormBodyFileReadsBackAsSaved() throws Exception {
        assertThat(config("worm", "7").blueprint().body()).isEqualTo(BodyDefinition.chain(7));

        Path file = Files.writeString(dir.resolve("worm.body"), BodyFile.format(BodyDefinition.chain(7)));
        RunConfig run = config(file.toString(), null);
        Path settings = Files.writeString(dir.resolve("run.properties"), SettingsFile.format(run, "test"));
        assertThat(RunConfig.layered(SettingsFile.defaults(), java.util.List.of(settings), SettingValues.empty())
                .blueprint().body()).isEqualTo(BodyDefinition.chain(7));
    }
}
