package net.geneticreanimation.gui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InputFileException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

class BodyTextTest {
    @TempDir
    Path folder;

    static java.util.List<String> shipped() {
        return BodyFile.SHIPPED;
    }

    /**
     * Every shipped body opened and saved unchanged reads back to the same body, and saving it
     * again changes nothing; those written in the canonical form already (all but the starfish,
     * whose numbers have trailing zeros: "-300.00") are the same file, byte for byte.
     */
    @ParameterizedTest
    @MethodSource("shipped")
    void aShippedBodyOpenedAndSavedUnchangedIsTheSameBodyAndMostlyTheSameFile(String name) throws Exception {
        Path original = Path.of("config", "bodies", name + ".body");
        Path copy = folder.resolve(name + ".body");
        BodyDraft opened = BodyText.open(original);

        BodyDraft written = BodyText.save(opened, copy);
        byte[] once = Files.readAllBytes(copy);
        BodyText.save(written, copy);

        assertThat(written).isEqualTo(opened);
        assertThat(BodyFile.read(copy)).isEqualTo(BodyFile.shipped(name));
        assertThat(Files.readAllBytes(copy)).isEqualTo(once);
        if (!name.equals("starfish")) {
            assertThat(Files.readString(copy, StandardCharsets.ISO_8859_1))
                    .isEqualTo(Files.readString(original, StandardCharsets.ISO_8859_1));
        }
    }

    @Test
    void aFileNotInCanonicalFormIsWrittenCanonicallyAndReadsBackToTheSameBody() throws Exception {
        Path file = folder.resolve("crawler.body");
        Files.writeString(file, "# a crawler\r\n\r\npart tail 20.0 10 -330 170\r\n# the middle\r\n"
                + "part trunk   30 12 -295 169 density 2.00\r\npart head 20 10 -260 170 angle 0\r\n"
                + "joint hip tail trunk -315 170\r\njoint neck trunk head -275 170 limits -1.2 1.2 drive servo\r\n"
                + "track head\r\n");
        BodyDefinition before = BodyFile.read(file);
        Path saved = folder.resolve("saved").resolve("crawler.body");
        Files.createDirectories(saved.getParent());

        BodyText.save(BodyText.open(file), saved);

        assertThat(Files.readString(saved)).isEqualTo("# a crawler\n\npart tail 20 10 -330 170\n"
                + "part trunk 30 12 -295 169 density 2\npart head 20 10 -260 170\njoint hip tail trunk -315 170\n"
                + "joint neck trunk head -275 170 drive servo limits -1.2 1.2\ntrack head\n");
        assertThat(BodyFile.read(saved)).isEqualTo(before);
    }

    @Test
    void theBodyIsNamedAfterTheFileItIsSavedAs() throws Exception {
        BodyDraft draft = BodyText.open(Path.of("config", "bodies", "biped.body"));

        BodyDraft written = BodyText.save(draft, folder.resolve("my-biped.body"));

        assertThat(written.name()).isEqualTo("my-biped");
    }

    @Test
    void aDraftWithAProblemIsNotWritten() {
        BodyDraft one = BodyDraft.empty("one").addPart(20, 10, -300, 170);
        Path target = folder.resolve("one.body");

        assertThatThrownBy(() -> BodyText.save(one, target)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("a body needs at least 2 parts, has 1");
        assertThat(target).doesNotExist();
    }

    @Test
    void aBrokenFileIsRefusedWithItsLine() throws IOException {
        Path file = folder.resolve("bad.body");
        Files.writeString(file, "part a 20 10 -300 170\npart b 20 10 -305 170\njoint j a b -290 170\ntrack a\n");

        assertThatThrownBy(() -> BodyText.open(file)).isInstanceOf(InputFileException.class)
                .hasMessage(file + ":2: part b overlaps part a at rest");
    }
}
