package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.Optional;
import net.geneticreanimation.io.Installation;
import org.junit.jupiter.api.Test;

/** Help > About names the version, where runs go, where the examples are and the display's scale. */
class AboutTest {
    @Test
    void itNamesTheVersionTheFoldersAndTheScale() {
        Installation installed = new Installation(Optional.of(Path.of("/opt/genetic-reanimation/bin/genetic-reanimation")),
                Path.of("/home/ada/.local/share/genetic-reanimation/runs"), Optional.of(Path.of("/opt/genetic-reanimation/lib/app")),
                Optional.empty());
        String text = About.text("1.2.3", installed, 2);
        assertThat(text).startsWith("Genetic Reanimation 1.2.3\n")
                .contains("New runs go under: /home/ada/.local/share/genetic-reanimation/runs")
                .contains("Examples: /opt/genetic-reanimation/lib/app")
                .contains("Display scale: 200 %");
    }

    @Test
    void withoutExamplesItSaysSo() {
        String text = About.text("1.2.3", new Installation(Optional.empty(), Path.of("runs"), Optional.empty(),
                Optional.empty()), 1.5);
        assertThat(text).contains("New runs go under: " + Path.of("runs").toAbsolutePath())
                .contains("Examples: not installed").contains("Display scale: 150 %");
    }
}
