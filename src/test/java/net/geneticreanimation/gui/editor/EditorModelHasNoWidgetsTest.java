package net.geneticreanimation.gui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** The body editor's model (this package, not its window) uses no Swing or AWT, so it is tested without a display. */
class EditorModelHasNoWidgetsTest {
    @Test
    void theEditorsModelUsesNoSwingOrAwt() throws IOException {
        Path folder = Path.of("src", "main", "java", "net", "geneticreanimation", "gui", "editor");
        List<Path> sources;
        try (Stream<Path> files = Files.list(folder)) {
            sources = files.filter(f -> f.toString().endsWith(".java")).sorted().toList();
        }

        assertThat(sources).hasSizeGreaterThanOrEqualTo(5);
        for (Path source : sources) {
            assertThat(Files.readString(source)).as(source.toString()).doesNotContain("javax.swing")
                    .doesNotContain("java.awt");
        }
    }
}
