package net.geneticreanimation;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Keeps the arrows of docs/architecture.md true by reading the sources: which of our packages
 * each package may use (by import or by a fully qualified name in the code), that the simulation
 * core knows nothing of the window (Swing, AWT, JFreeChart) or picocli, and that nothing which
 * affects results reads the clock or an unseeded random source.
 */
class ArchitectureTest {
    private static final Path SOURCES = Path.of("src", "main", "java", "net", "geneticreanimation");
    /** One of our packages named in code: in an import or written out in full, as {@code net.geneticreanimation.gui.Foo}. */
    private static final Pattern OWN_PACKAGE = Pattern.compile("\\bnet\\.geneticreanimation\\.([a-z]\\w*)\\.");
    /** What is not code: comments, text blocks, string and character literals (in the order they must be tried). */
    private static final Pattern NOT_CODE = Pattern.compile(
            "/\\*.*?\\*/|//[^\n]*|\"\"\"(?:\\\\.|[^\\\\])*?\"\"\"|\"(?:\\\\.|[^\"\\\\\n])*\"|'(?:\\\\.|[^'\\\\\n])*'",
            Pattern.DOTALL);

    /** Our packages each package may import; a package not listed here fails the test until it is placed. */
    private static final Map<String, Set<String>> ALLOWED = Map.ofEntries(
            Map.entry("base", Set.of()),
            Map.entry("brain", Set.of("base")),
            Map.entry("evolution", Set.of("base")),
            Map.entry("search", Set.of("base", "evolution")),
            Map.entry("creature", Set.of("base", "brain")),
            Map.entry("sim", Set.of("base", "creature", "brain", "evolution")),
            Map.entry("io", Set.of("base", "evolution", "brain", "creature", "sim")),
            Map.entry("run", Set.of("base", "sim", "evolution", "search", "io", "creature", "brain")),
            Map.entry("experiment", Set.of("base", "sim", "evolution", "search", "io", "run", "creature", "brain")),
            Map.entry("render", Set.of("base", "sim", "evolution", "search", "io", "run", "creature", "brain", "experiment")),
            Map.entry("gui", Set.of("base", "sim", "evolution", "search", "io", "run", "creature", "brain", "render")),
            Map.entry("bench", Set.of("base", "sim", "evolution", "search", "io", "run", "creature", "brain", "experiment")),
            Map.entry("cli", Set.of("base", "sim", "evolution", "search", "io", "run", "creature", "brain", "gui", "bench", "render", "experiment")));

    private static final Set<String> CORE = Set.of("base", "brain", "evolution", "search", "creature", "sim", "io", "run", "experiment");
    private static final List<String> USER_INTERFACE_LIBRARIES = List.of("javax.swing", "java.awt", "org.jfree", "picocli");
    private static final List<String> NONDETERMINISM = List.of("Math.random", "new Random(", "ThreadLocalRandom",
            "System.currentTimeMillis", "System.nanoTime", "Instant.now", "LocalDateTime.now", "new HashMap",
            "new HashSet", "Collectors.toSet", "Collectors.groupingBy");

    private record Source(String packageName, Path path, String text) {
        /** Our other packages this source uses, in order of first use. */
        Set<String> usedPackages() {
            Set<String> used = new LinkedHashSet<>();
            Matcher names = OWN_PACKAGE.matcher(code(text));
            while (names.find()) {
                if (!names.group(1).equals(packageName)) {
                    used.add(names.group(1));
                }
            }
            return used;
        }
    }

    /** {@code text} without its comments and literals, each replaced by a space. */
    static String code(String text) {
        return NOT_CODE.matcher(text).replaceAll(" ");
    }

    private static List<Source> sources() throws IOException {
        List<Source> sources = new ArrayList<>();
        try (Stream<Path> files = Files.walk(SOURCES)) {
            for (Path file : files.filter(f -> f.toString().endsWith(".java")).sorted().toList()) {
                String packageName = SOURCES.relativize(file).getName(0).toString();
                sources.add(new Source(packageName, file, Files.readString(file)));
            }
        }
        return sources;
    }

    @Test
    void everyPackageUsesOnlyThePackagesItMayUse() throws IOException {
        List<Source> sources = sources();
        for (Source source : sources) {
            assertThat(ALLOWED).as("package of " + source.path() + " must be placed in the architecture")
                    .containsKey(source.packageName());
            for (String used : source.usedPackages()) {
                assertThat(ALLOWED.get(source.packageName())).as(source.path() + " uses " + used).contains(used);
            }
        }
        // A package renamed away would leave its rule checking nothing.
        assertThat(sources.stream().map(Source::packageName).distinct()).as("packages with sources")
                .containsAll(ALLOWED.keySet());
    }

    @Test
    void aFullyQualifiedNameInCodeCountsAsAUseButOneInACommentOrStringDoesNot() {
        Source source = new Source("sim", Path.of("Example.java"), """
                package net.geneticreanimation.sim;
                /** See {@link net.geneticreanimation.io.RunFolder}. */
                class Example {
                    // net.geneticreanimation.evolution.Genome is only mentioned
                    String name = "net.geneticreanimation.cli.Main";
                    char c = '"';
                    net.geneticreanimation.gui.MainWindow window;
                    Object net = net.geneticreanimation.creature.Animal.class;
                }
                """);

        assertThat(source.usedPackages()).containsExactly("gui", "creature");
    }

    @Test
    void theSimulationCoreKnowsNothingOfTheUserInterface() throws IOException {
        for (Source source : sources()) {
            if (CORE.contains(source.packageName())) {
                for (String library : USER_INTERFACE_LIBRARIES) {
                    assertThat(source.text()).as(source.path() + " uses " + library).doesNotContain(library + ".");
                }
            }
        }
    }

    /** Drawing without a window: JFreeChart and AWT imaging, never a Swing widget or picocli. */
    @Test
    void renderingNeedsNoWindow() throws IOException {
        for (Source source : sources()) {
            if (source.packageName().equals("render")) {
                for (String library : List.of("javax.swing", "picocli", "org.jfree.chart.ChartPanel", "java.awt.Frame",
                        "java.awt.Window", "java.awt.Component")) {
                    assertThat(source.text()).as(source.path() + " uses " + library).doesNotContain(library);
                }
            }
        }
    }

    /** Only the command that opens the window knows the window: recording and replaying headless draw with render. */
    @Test
    void onlyTheGuiCommandImportsTheGui() throws IOException {
        for (Source source : sources()) {
            if (source.packageName().equals("cli") && !source.path().endsWith("GuiCommand.java")) {
                assertThat(source.usedPackages()).as(source.path().toString()).doesNotContain("gui");
            }
        }
    }

    @Test
    void theBrainAndTheGeneticAlgorithmUseTheJdkOnly() throws IOException {
        for (Source source : sources()) {
            if (source.packageName().equals("brain") || source.packageName().equals("evolution")) {
                assertThat(source.text()).as(source.path().toString()).doesNotContain("org.jbox2d");
            }
        }
    }

    @Test
    void nothingThatAffectsResultsReadsTheClockOrAnUnseededRandomSource() throws IOException {
        for (Source source : sources()) {
            assertThat(source.text()).as(source.path().toString()).doesNotContain("Math.random");
            if (CORE.contains(source.packageName())) {
                for (String call : NONDETERMINISM) {
                    assertThat(source.text()).as(source.path() + " uses " + call).doesNotContain(call);
                }
            }
        }
    }
}
