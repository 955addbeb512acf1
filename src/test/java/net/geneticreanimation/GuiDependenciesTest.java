package net.geneticreanimation;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** The core knows nothing of the window: no core package imports the gui package, Swing, AWT or JFreeChart. */
class GuiDependenciesTest {
    private static final Path SOURCES = Path.of("src/main/java/net/geneticreanimation");
    private static final List<String> FORBIDDEN = List.of("import net.geneticreanimation.gui.", "import javax.swing.",
            "import java.awt.", "import org.jfree.");

    @ParameterizedTest
    @ValueSource(strings = {"brain", "evolution", "creature", "sim", "io", "run"})
    void aCorePackageDoesNotImportTheGuiOrAToolkit(String corePackage) throws IOException {
        try (Stream<Path> files = Files.walk(SOURCES.resolve(corePackage))) {
            List<Path> sources = files.filter(f -> f.toString().endsWith(".java")).toList();
            assertThat(sources).isNotEmpty();
            for (Path source : sources) {
                for (String line : Files.readAllLines(source)) {
                    assertThat(FORBIDDEN).as(source + ": " + line).noneMatch(line.strip()::startsWith);
                }
            }
        }
    }
}
