package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The real window driven as a user drives it, on a real (virtual) X display: real key presses,
 * real dialogs, each case a {@link WindowScenarios} scenario run here, its checks failing the
 * test with what was not so. Tagged {@code window}: Surefire runs it in a JVM of its own on a
 * display (pom.xml, scripts/on-display/bin/java); without one it is skipped, or fails when
 * {@code CI=true}.
 */
@Tag("window")
class WindowInteractionTest {
    private static final int GENERATIONS = 5;

    @TempDir
    static Path shared;
    @TempDir
    Path temp;

    /** A complete run of 5 generations of 6 worms (the settings of {@code evolve --seed 4 ...}); a replay at 0.25x lasts 25 s. */
    private static Path complete;

    @BeforeAll
    static void evolveOnce() {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started (install the xvfb"
                    + " package, as scripts/test.sh does)", System.getenv());
        }
        complete = SmallRuns.run(SmallRuns.settings("seed=4", "population=6", "generations=" + GENERATIONS,
                "lifespan=3000"), shared.resolve("complete"));
    }

    @AfterEach
    void closeTheWindows() throws Exception {
        WindowScenarios.closeAll();
    }

    @Test
    void aCompleteRunOpensWithEveryGenerationAndItsGenerationThreeReplaysExactly() throws Exception {
        WindowScenarios.openRunAndReplayGeneration(complete, 3);
    }

    @Test
    void aFolderWhoseRunPropertiesThisProgramDidNotWriteIsRefusedAndLeftAsItWas() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("foreign"));
        Files.writeString(folder.resolve(RunFolder.SETTINGS), "# my own notes\npopulation=10\n");
        Files.writeString(folder.resolve("notes.txt"), "mine\n");
        Map<String, String> before = listing(folder);

        WindowScenarios.refuseForeignRunFolder(folder);

        assertThat(listing(folder)).isEqualTo(before);
    }

    @Test
    void savingOverAnExistingFileAsksFirstAndCancelKeepsIt() throws Exception {
        Path genome = complete.resolve(RunFolder.bestFileName(GENERATIONS - 1));
        Path existing = Files.writeString(temp.resolve("keep.txt"), "not a genome, but mine\n");

        WindowScenarios.saveOverAnExistingFileAsks(genome, existing);
    }

    @Test
    void atTheMinimumSizeEveryControlIsShownWhole() throws Exception {
        WindowScenarios.everythingIsReachableAtTheMinimumSize(complete);
    }

    @Test
    void theWholeGenerationShowsEveryWormAndTheBrainsColoursStepWithTheReplay() throws Exception {
        WindowScenarios.wholeGenerationAndBrain(complete);
    }

    @ParameterizedTest
    @ValueSource(strings = {"list", "world", "button"})
    void everyShortcutWorksWhereverTheFocusIs(String focus) throws Exception {
        WindowScenarios.shortcutsWorkWhereverTheFocusIs(complete, focus);
    }

    @Test
    void oneRunIsShownAtATimeAfterAClickOnAnOldGenerationF5OpenRunAndOpenGenomeReplaceIt() throws Exception {
        WindowScenarios.oneRunIsShownAtATime(complete,
                Path.of(System.getProperty("basedir", "."), "recordings", "tumbler", "best.txt").toAbsolutePath());
    }

    @Test
    void aReplayIsExaminedWithTheSeekBarSingleStepsSpeedKeysAndADragThatPans() throws Exception {
        WindowScenarios.lookClosely(complete, 2000);
    }

    @Test
    void inASettingsFieldCtrlShiftOActsAndTheArrowsMoveTheCaret() throws Exception {
        WindowScenarios.shortcutsInASettingsField(complete);
    }

    /** Every file's name, size and modification time. */
    private static Map<String, String> listing(Path folder) throws IOException {
        Map<String, String> files = new TreeMap<>();
        try (Stream<Path> all = Files.list(folder)) {
            for (Path file : all.toList()) {
                files.put(file.getFileName().toString(), Files.size(file) + " " + Files.getLastModifiedTime(file));
            }
        }
        return files;
    }
}
