package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The real window driven as a user drives it, on a real (virtual) X display: real key presses,
 * real dialogs. Each case runs a {@link WindowScenarios} scenario in a process of its own.
 */
class WindowInteractionTest {
    private static final int GENERATIONS = 5;

    @TempDir
    static Path shared;
    @TempDir
    Path temp;

    /** A complete run of 5 generations of 6 worms, written by {@code evolve}; a replay at 0.25x lasts 25 s. */
    private static Path complete;

    @BeforeAll
    static void evolveOnce() {
        complete = SmallRuns.evolve("--seed", "4", "--population", "6", "--generations", Integer.toString(GENERATIONS),
                "--lifespan", "3000", "--threads", "1").into(shared.resolve("complete"));
    }

    /** Runs a scenario in its own process (working in {@code temp}), returning what it printed. */
    private String scenario(String... args) throws Exception {
        return scenarioWith(null, args);
    }

    /** As {@link #scenario(String...)}, with the display's X resources {@code resources} (null: as they are). */
    private String scenarioWith(String resources, String... args) throws Exception {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), WindowScenarios.class.getName()));
        command.addAll(List.of(args));
        Path log = temp.resolve("scenario.txt");
        try (VirtualDisplay display = VirtualDisplay.open()) {
            ProcessBuilder builder = new ProcessBuilder(command).directory(temp.toFile()).redirectErrorStream(true)
                    .redirectOutput(log.toFile());
            builder.environment().put("DISPLAY", display.name());
            builder.environment().remove("GDK_SCALE");
            // Xvfb forgets the resources when its last client leaves: one stays connected till the end.
            Process holder = resources == null ? null : setResources(display, resources);
            try {
                Process process = builder.start();
                // A bound for a hung window, not a measurement.
                assertThat(process.waitFor(5, TimeUnit.MINUTES)).as("the scenario ended").isTrue();
                String output = Files.readString(log, StandardCharsets.UTF_8);
                assertThat(process.exitValue()).as(output).isZero();
                assertThat(output).contains("PASS");
                return output;
            } finally {
                if (holder != null) {
                    holder.destroy();
                }
            }
        }
    }

    /**
     * Sets the X resources of {@code display} to {@code resources}, and returns the client that
     * keeps them there (a display without clients resets); skips the test without xprop (fails it on CI).
     */
    private static Process setResources(VirtualDisplay display, String resources) throws Exception {
        Process holder;
        try {
            ProcessBuilder spy = new ProcessBuilder("xprop", "-root", "-spy", "RESOURCE_MANAGER")
                    .redirectErrorStream(true);
            spy.environment().put("DISPLAY", display.name());
            holder = spy.start();
            // Its first line comes once it is connected.
            new java.io.BufferedReader(new java.io.InputStreamReader(holder.getInputStream(), StandardCharsets.UTF_8))
                    .readLine();
        } catch (IOException e) {
            throw VirtualDisplay.unavailable("xprop (x11-utils) is needed to set the display's resources: "
                    + e.getMessage(), System.getenv());
        }
        ProcessBuilder set = new ProcessBuilder("xprop", "-root", "-f", "RESOURCE_MANAGER", "8s", "-set",
                "RESOURCE_MANAGER", resources).inheritIO();
        set.environment().put("DISPLAY", display.name());
        Process xprop = set.start();
        assertThat(xprop.waitFor(30, TimeUnit.SECONDS) && xprop.exitValue() == 0).as("xprop set the resources").isTrue();
        return holder;
    }

    @Test
    void aCompleteRunOpensWithEveryGenerationAndItsGenerationThreeReplaysExactly() throws Exception {
        scenario("open-run", complete.toString(), "3");
    }

    @Test
    void aFolderWhoseRunPropertiesThisProgramDidNotWriteIsRefusedAndLeftAsItWas() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("foreign"));
        Files.writeString(folder.resolve(RunFolder.SETTINGS), "# my own notes\npopulation=10\n");
        Files.writeString(folder.resolve("notes.txt"), "mine\n");
        Map<String, String> before = listing(folder);

        scenario("refuse-foreign", folder.toString());

        assertThat(listing(folder)).isEqualTo(before);
    }

    @Test
    void savingOverAnExistingFileAsksFirstAndCancelKeepsIt() throws Exception {
        Path genome = complete.resolve(RunFolder.bestFileName(GENERATIONS - 1));
        Path existing = Files.writeString(temp.resolve("keep.txt"), "not a genome, but mine\n");

        scenario("save-asks", genome.toString(), existing.toString());
    }

    @Test
    void atTheMinimumSizeEveryControlIsShownWhole() throws Exception {
        scenario("layout", complete.toString());
    }

    @Test
    void theWholeGenerationShowsEveryWormAndTheBrainsColoursStepWithTheReplay() throws Exception {
        scenario("views", complete.toString());
    }

    @ParameterizedTest
    @ValueSource(strings = {"list", "world", "button"})
    void everyShortcutWorksWhereverTheFocusIs(String focus) throws Exception {
        scenario("shortcuts", complete.toString(), focus);
    }

    @Test
    void oneRunIsShownAtATimeAfterAClickOnAnOldGenerationF5OpenRunAndOpenGenomeReplaceIt() throws Exception {
        scenario("one-run-shown", complete.toString(), Path.of("recordings/tumbler/best.txt").toAbsolutePath().toString());
    }

    @Test
    void aReplayIsExaminedWithTheSeekBarSingleStepsSpeedKeysAndADragThatPans() throws Exception {
        scenario("look-closely", complete.toString(), "2000");
    }

    @Test
    void inASettingsFieldCtrlShiftOActsAndTheArrowsMoveTheCaret() throws Exception {
        scenario("settings-field", complete.toString());
    }

    @Test
    void onAScreenOf192DpiTheWindowScalesTwiceWithNothingSet() throws Exception {
        scenarioWith("Xft.dpi:\t192\nXft.antialias:\t1\n", "hidpi", "2");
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
