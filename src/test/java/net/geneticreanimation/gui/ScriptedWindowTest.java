package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A scripted window ({@code --exit-when-done}) never waits on a dialog: it prints the problem and exits. */
class ScriptedWindowTest {
    @TempDir
    Path temp;

    private int runOn(VirtualDisplay display, Path log, String... args) throws Exception {
        ProcessBuilder builder = new ProcessBuilder(GeneticReanimation.javaCommand(args))
                .redirectErrorStream(true).redirectOutput(log.toFile());
        builder.environment().put("DISPLAY", display.name());
        Process gui = builder.start();
        // A bound for a hung window (a modal dialog nobody can close), not a measurement.
        boolean ended = gui.waitFor(3, TimeUnit.MINUTES);
        if (!ended) {
            gui.destroyForcibly();
        }
        assertThat(ended).as("the window closed by itself").isTrue();
        return gui.exitValue();
    }

    @Test
    void aRunFolderThatAlreadyHoldsARunIsPrintedNotShownInADialog() throws Exception {
        Path existing = SmallRuns.run(SmallRuns.config(2, 4, 20, 1), temp.resolve("run"));
        Path log = temp.resolve("output.txt");
        int exit;
        try (VirtualDisplay display = VirtualDisplay.open()) {
            exit = runOn(display, log, "gui", "--out", existing.toString(), "--population", "4", "--lifespan", "20",
                    "--generations", "2", "--exit-when-done");
        }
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
                int exit = runOn(display, log, "gui", "--out", out.toString(), "--population", "4", "--lifespan", "20",
                        "--generations", "2", "--screenshot", shot.toString());
                assertThat(exit).as(out.toString()).isEqualTo(2);
                assertThat(Files.readAllLines(log)).singleElement().asString().startsWith("genetic-reanimation gui: ")
                        .contains(out.toString());
            }
        }
        assertThat(shot).doesNotExist();
        assertThat(file).isEmptyFile();
    }
}
