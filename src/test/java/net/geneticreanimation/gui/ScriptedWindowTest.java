package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A scripted window ({@code --exit-when-done}) never waits on a dialog: it prints the problem and exits. */
class ScriptedWindowTest {
    @TempDir
    Path temp;

    @Test
    void aRunFolderThatAlreadyHoldsARunIsPrintedNotShownInADialog() throws Exception {
        Path existing = SmallRuns.run(SmallRuns.config(2, 4, 20, 1), temp.resolve("run"));
        Path log = temp.resolve("output.txt");
        int exit = ScriptedWindow.run(log, "gui", "--out", existing.toString(), "--population", "4", "--lifespan",
                "20", "--generations", "2", "--exit-when-done");
        assertThat(exit).isEqualTo(2);
        assertThat(Files.readAllLines(log)).singleElement().asString().startsWith("genetic-reanimation gui: ")
                .contains(existing + ": already holds a run");
    }

    @Test
    void aScreenshotRunIntoAFolderItCannotTakeIsPrintedAndExitsTwo() throws Exception {
        Path file = Files.writeString(temp.resolve("f"), "");
        Path existing = SmallRuns.run(SmallRuns.config(2, 4, 20, 1), temp.resolve("run"));
        Path shot = temp.resolve("s.png");
        try (VirtualDisplay display = VirtualDisplay.open()) {
            for (Path out : new Path[] {file, existing}) {
                Path log = temp.resolve("output-" + out.getFileName() + ".txt");
                int exit = ScriptedWindow.run(display, log, "gui", "--out", out.toString(), "--population", "4",
                        "--lifespan", "20", "--generations", "2", "--screenshot", shot.toString());
                assertThat(exit).as(out.toString()).isEqualTo(2);
                assertThat(Files.readAllLines(log)).singleElement().asString().startsWith("genetic-reanimation gui: ")
                        .contains(out.toString());
            }
        }
        assertThat(shot).doesNotExist();
        assertThat(file).isEmptyFile();
    }
}
