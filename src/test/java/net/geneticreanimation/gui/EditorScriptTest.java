package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import net.geneticreanimation.cli.ExitCode;
import net.geneticreanimation.gui.editor.window.EditorWindow;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.Pixels;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code gui --edit FILE}: scripted, a picture of the body editor and exit 0; a bad body file or option, exit 2. */
class EditorScriptTest {
    @TempDir
    Path temp;

    @Test
    void theEditorOnTheQuadrupedIsPicturedAndTheFileLeftAsItWas() throws Exception {
        Path body = Files.copy(Path.of("config", "bodies", "quadruped.body"), temp.resolve("quadruped.body"));
        byte[] before = Files.readAllBytes(body);
        Path shot = temp.resolve("editor.png");
        Path log = temp.resolve("output.txt");
        int exit = ScriptedWindow.run(log, "gui", "--edit", body.toString(), "--screenshot", shot.toString(),
                "--exit-when-done");

        assertThat(exit).as(Files.readString(log, StandardCharsets.UTF_8)).isZero();
        BufferedImage image = ImageIO.read(shot.toFile());
        assertThat(image.getWidth()).isGreaterThan(800);
        assertThat(Pixels.count(image, EditorWindow.TRACKED_FILL, 0)).as("the torso").isGreaterThan(3000);
        assertThat(Pixels.count(image, EditorWindow.PART_FILL, 0)).as("the legs").isGreaterThan(3000);
        assertThat(Pixels.count(image, EditorWindow.FAULT, 10)).as("nothing at fault").isZero();
        assertThat(Files.readAllBytes(body)).isEqualTo(before);
    }

    @Test
    void aNewBodysFileIsNotWrittenUntilSaved() throws Exception {
        Path body = temp.resolve("mine.body");
        Path log = temp.resolve("output.txt");
        int exit = ScriptedWindow.run(log, "gui", "--edit", body.toString(), "--exit-when-done");

        assertThat(exit).as(Files.readString(log, StandardCharsets.UTF_8)).isZero();
        assertThat(body).doesNotExist();
    }

    @Test
    void aBodyFileWithAProblemIsRefusedInOneLineBeforeAnyWindowOpens() throws Exception {
        Path body = Files.writeString(temp.resolve("bad.body"),
                "part a 20 10 -300 170\npart b 20 10 -305 170\njoint j a b -290 170\ntrack a\n");
        Path shot = temp.resolve("never.png");

        GeneticReanimation.assertRefusedInOneLine(body + ":2: part b overlaps part a at rest", shot,
                "gui", "--edit", body.toString(), "--screenshot", shot.toString(), "--exit-when-done");
    }

    @Test
    void theScreenshotMayNotOverwriteTheBodyAndNoRunFolderGoesWithEdit() throws Exception {
        Path body = Files.copy(Path.of("config", "bodies", "biped.body"), temp.resolve("biped.body"));
        byte[] before = Files.readAllBytes(body);

        GeneticReanimation.Result overwrite = GeneticReanimation.run("gui", "--edit", body.toString(), "--screenshot",
                body.toString());
        GeneticReanimation.Result withRun = GeneticReanimation.run("gui", "--edit", body.toString(), "--out",
                temp.resolve("run").toString());

        assertThat(overwrite.exitCode()).as(overwrite.err()).isEqualTo(ExitCode.USAGE);
        assertThat(overwrite.err().strip()).startsWith("genetic-reanimation gui: ").doesNotContain("\n");
        assertThat(Files.readAllBytes(body)).isEqualTo(before);
        assertThat(withRun.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(withRun.err().strip()).isEqualTo("genetic-reanimation gui: --edit opens the body editor: give no run"
                + " folder, --resume or --out with it (see 'genetic-reanimation gui --help')");
        assertThat(temp.resolve("run")).doesNotExist();
    }
}
