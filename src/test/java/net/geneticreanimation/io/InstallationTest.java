package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Where runs go and the examples are: the checkout's from the jar, the user's and the package's when installed. */
class InstallationTest {
    private static final Path LAUNCHER = Path.of("/opt/genetic-reanimation/bin/genetic-reanimation");

    @TempDir
    Path temp;

    private static Map<String, String> installed(String os) {
        return Map.of(Installation.LAUNCHER_PROPERTY, LAUNCHER.toString(), "os.name", os, "user.home", "/home/ada",
                Installation.EXAMPLES_PROPERTY, "/opt/genetic-reanimation/lib/app");
    }

    @Test
    void fromTheJarRunsGoUnderRunsInTheWorkingFolderAndTheExamplesAreTheCheckouts() throws Exception {
        Path checkout = temp.resolve("checkout");
        Files.createDirectories(checkout.resolve("recordings"));
        Installation installation = Installation.of(Map.of("os.name", "Linux", "user.home", "/home/ada"), Map.of(),
                Optional.of(checkout.resolve("target").resolve("genetic-reanimation.jar")));
        assertThat(installation.launcher()).isEmpty();
        assertThat(installation.runs()).isEqualTo(Path.of("runs"));
        assertThat(installation.examples()).contains(checkout);
    }

    @Test
    void creatureCardsGoBesideTheRunsInACheckoutAndInTheUsersDataFolder() {
        assertThat(Installation.of(Map.of(), Map.of(), Optional.empty()).cards()).isEqualTo(Path.of("cards"));
        assertThat(Installation.of(installed("Linux"), Map.of(), Optional.empty()).cards())
                .isEqualTo(Path.of("/home/ada/.local/share/genetic-reanimation/cards"));
        assertThat(Installation.of(installed("Windows 11"), Map.of("LOCALAPPDATA", "C:/Users/ada/AppData/Local"),
                Optional.empty()).cards()).isEqualTo(Path.of("C:/Users/ada/AppData/Local/Genetic Reanimation/cards"));
    }

    @Test
    void theJarIsKnownOnlyWhenTheClassesCameFromOne() {
        Path jar = temp.resolve("genetic-reanimation.jar");
        assertThat(Installation.of(Map.of(), Map.of(), Optional.of(jar)).jar()).contains(jar);
        assertThat(Installation.of(Map.of(), Map.of(), Optional.of(temp.resolve("classes"))).jar()).isEmpty();
        assertThat(Installation.of(installed("Linux"), Map.of(), Optional.empty()).jar()).isEmpty();
    }

    @Test
    void fromAJarOutsideACheckoutThereAreNoExamples() {
        Installation installation = Installation.of(Map.of(), Map.of(),
                Optional.of(temp.resolve("lib").resolve("genetic-reanimation.jar")));
        assertThat(installation.examples()).isEmpty();
    }

    @Test
    void installedOnLinuxRunsGoIntoTheUsersDataFolder() {
        Installation installation = Installation.of(installed("Linux"), Map.of(), Optional.empty());
        assertThat(installation.launcher()).contains(LAUNCHER);
        assertThat(installation.runs()).isEqualTo(Path.of("/home/ada/.local/share/genetic-reanimation/runs"));
        assertThat(installation.examples()).contains(Path.of("/opt/genetic-reanimation/lib/app"));
    }

    @Test
    void installedOnLinuxAnAbsoluteXdgDataHomeIsFollowedAndARelativeOneIgnored() {
        assertThat(Installation.of(installed("Linux"), Map.of("XDG_DATA_HOME", "/data/ada"), Optional.empty()).runs())
                .isEqualTo(Path.of("/data/ada/genetic-reanimation/runs"));
        assertThat(Installation.of(installed("Linux"), Map.of("XDG_DATA_HOME", "data"), Optional.empty()).runs())
                .isEqualTo(Path.of("/home/ada/.local/share/genetic-reanimation/runs"));
    }

    @Test
    void installedOnLinuxTheHomeIsTheEnvironmentsWhenItNamesOne() {
        assertThat(Installation.of(installed("Linux"), Map.of("HOME", "/tmp/home"), Optional.empty()).runs())
                .isEqualTo(Path.of("/tmp/home/.local/share/genetic-reanimation/runs"));
    }

    @Test
    void installedOnMacOsAndWindowsRunsGoWhereEachKeepsApplicationFiles() {
        assertThat(Installation.of(installed("Mac OS X"), Map.of(), Optional.empty()).runs())
                .isEqualTo(Path.of("/home/ada/Library/Application Support/Genetic Reanimation/runs"));
        assertThat(Installation.of(installed("Windows 11"), Map.of("LOCALAPPDATA", "/users/ada/local"), Optional.empty())
                .runs()).isEqualTo(Path.of("/users/ada/local/Genetic Reanimation/runs"));
        assertThat(Installation.of(installed("Windows 11"), Map.of(), Optional.empty()).runs())
                .isEqualTo(Path.of("/home/ada/AppData/Local/Genetic Reanimation/runs"));
    }
}
