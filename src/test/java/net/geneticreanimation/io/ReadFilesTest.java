package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.creature.BodyDefinition;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The list of what a command reads, and the output rule checked against it. */
class ReadFilesTest {
    @TempDir
    Path dir;

    @Test
    void aSettingsFileBringsTheBodyFileItNames() throws IOException {
        Path body = Files.writeString(dir.resolve("b.body"), BodyFile.format(BodyDefinition.WORM));
        Path settings = Files.writeString(dir.resolve("c.properties"), "lifespan=100\nbody=" + body + "\n");

        assertThat(new ReadFiles().settings(settings).list()).containsExactly(settings, body);
        assertThatThrownBy(() -> OutputFiles.check("--trace", body, new ReadFiles().settings(settings)))
                .isInstanceOf(OutputFiles.Refused.class).hasMessage("--trace: " + body
                        + " is also an input of this command; choose another file");
    }

    @Test
    void aGenomeBringsItsFoldersSettingsAndTheirBodyFiles() throws IOException {
        Path body = Files.writeString(dir.resolve("own.body"), BodyFile.format(BodyDefinition.WORM));
        Path genome = dir.resolve("worm.txt");
        Files.writeString(dir.resolve("worm" + SavedGenome.OWN_SETTINGS_SUFFIX), "body=" + body + "\n");

        assertThat(new ReadFiles().genome(genome).list()).contains(genome, SavedGenome.besideSettings(genome),
                SavedGenome.ownSettings(genome), body);
    }

    @Test
    void optionsBringTheBodyFileTheyNameButNoShippedOrInlineBody() {
        SettingValues file = SettingValues.empty().with(Setting.BODY, "my.body", "--body");
        SettingValues shipped = SettingValues.empty().with(Setting.BODY, "quadruped", "--body");
        SettingValues inline = SettingValues.empty().with(Setting.BODY, BodyFile.inline(BodyDefinition.chain(3)
                .named("three")), "--body");

        assertThat(new ReadFiles().values(file).list()).containsExactly(Path.of("my.body"));
        assertThat(new ReadFiles().values(shipped).values(inline).values(SettingValues.empty()).list()).isEmpty();
    }

    @Test
    void aSettingsFileThatIsMissingOrMalformedIsListedAloneForItsCommandToRefuse() throws IOException {
        Path malformed = Files.writeString(dir.resolve("bad.properties"), "no equals sign\n");
        Path missing = dir.resolve("missing.properties");

        assertThat(new ReadFiles().settings(malformed).settings(missing).list()).containsExactly(malformed, missing);
    }

    @Test
    void aFileNamedLikeAnInlineBodyIsAFilesName() {
        assertThat(BodyFile.isInline("colon: name.body")).isFalse();
        assertThat(BodyFile.pathIn("colon: name.body")).contains(Path.of("colon: name.body"));
        assertThat(BodyFile.isInline(BodyFile.inline(BodyDefinition.chain(3).named("three")))).isTrue();
    }
}
