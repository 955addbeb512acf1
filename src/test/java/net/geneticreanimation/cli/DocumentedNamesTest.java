package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Every class the docs (outside docs/history) name in code quotes exists (the program's, its
 * tests' or its benchmarks'): {@code Trial},
 * {@code sim.Trial} (then in that package), {@code Trial.run} (its class), and every source path
 * such as {@code sim/Task.java}; so a class renamed, moved or removed cannot leave a doc
 * describing it. Read when the test runs.
 */
class DocumentedNamesTest {
    private static final Path SOURCES = Path.of("src/main/java/net/geneticreanimation");
    private static final Path TESTS = Path.of("src/test/java/net/geneticreanimation");
    private static final Path BENCHMARKS = Path.of("src/jmh/java/net/geneticreanimation");
    /** `Type`, `pkg.Type`, `Type.member`, `Type.member(...)`: a capital, then a lower-case letter. */
    private static final Pattern TYPE =
            Pattern.compile("((?:[a-z]+\\.)*)([A-Z][a-z]\\w*)(?:\\.\\w+(?:\\(.*\\))?)?(?:\\(\\))?");
    private static final Pattern SOURCE_PATH = Pattern.compile("[a-z]+(?:/[a-z]+)*/[A-Z]\\w*\\.java");
    private static final Pattern QUOTED = Pattern.compile("`([^`\\n]+)`");
    /** Named in the docs, not ours: the JDK's and the X server's. */
    private static final Set<String> NOT_OURS =
            Set.of("NaN", "Infinity", "Math", "StrictMath", "SplittableRandom", "Xft");
    /** The recipes' placeholders for the class a reader adds. */
    private static final Pattern PLACEHOLDER = Pattern.compile("New[A-Z]\\w*");

    @Test
    void everyQuotedClassAndSourcePathExists() throws IOException {
        Set<String> types = new TreeSet<>();
        Set<String> qualified = new TreeSet<>();
        for (Path root : List.of(SOURCES, TESTS, BENCHMARKS)) {
            if (!Files.isDirectory(root)) {
                continue;
            }
            try (Stream<Path> sources = Files.walk(root)) {
                for (Path source : sources.filter(p -> p.toString().endsWith(".java")).toList()) {
                    String pkg = root.relativize(source.getParent()).toString().replace('/', '.');
                    for (String type : declaredTypes(Files.readString(source, StandardCharsets.UTF_8))) {
                        types.add(type);
                        qualified.add(pkg + "." + type);
                    }
                }
            }
        }
        List<String> missing = new ArrayList<>();
        int checked = 0;
        try (Stream<Path> docs = Files.list(Path.of("docs"))) {
            for (Path doc : docs.filter(p -> p.toString().endsWith(".md")).sorted().toList()) {
                Matcher quoted = QUOTED.matcher(Files.readString(doc, StandardCharsets.UTF_8));
                while (quoted.find()) {
                    String name = quoted.group(1);
                    Matcher type = TYPE.matcher(name);
                    if (type.matches() && !NOT_OURS.contains(type.group(2))
                            && !PLACEHOLDER.matcher(type.group(2)).matches()) {
                        checked++;
                        String pkg = type.group(1);
                        boolean found = pkg.isEmpty()
                                ? types.contains(type.group(2))
                                : qualified.contains(pkg + type.group(2));
                        if (!found) {
                            missing.add(doc + ": " + name);
                        }
                    } else if (SOURCE_PATH.matcher(name).matches()
                            && !PLACEHOLDER.matcher(Path.of(name).getFileName().toString()).lookingAt()) {
                        checked++;
                        if (!Files.exists(SOURCES.resolve(name))) {
                            missing.add(doc + ": " + name);
                        }
                    }
                }
            }
        }
        assertThat(checked).as("names checked").isGreaterThan(300);
        assertThat(missing).as("names in the docs that the code does not have").isEmpty();
    }

    @Test
    void aRemovedClassIsFound() {
        assertThat(declaredTypes("public record Gap(int a) { enum Side { A } }")).containsExactly("Gap", "Side");
        Matcher m = TYPE.matcher("sim.Trial.run(...)");
        assertThat(m.matches()).isTrue();
        assertThat(m.group(1) + m.group(2)).isEqualTo("sim.Trial");
    }

    private static List<String> declaredTypes(String source) {
        List<String> names = new ArrayList<>();
        Matcher declared = Pattern.compile("\\b(?:class|record|enum|interface)\\s+([A-Z]\\w*)").matcher(source);
        while (declared.find()) {
            names.add(declared.group(1));
        }
        return names;
    }
}
