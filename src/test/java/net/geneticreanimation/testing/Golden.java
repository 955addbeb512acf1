package net.geneticreanimation.testing;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * Golden files: what a run wrote, compared byte for byte with the copy kept under
 * {@code src/test/resources/golden/}, so that a change of the model fails naming its first
 * differing line and shows in version control as a diff. To take a deliberate change, run the
 * test with {@code -Dgolden.update=true}: it writes the new files there instead of comparing.
 * Thread-safe (holds nothing).
 */
public final class Golden {
    private static final String ROOT = "/golden/";
    private static final Path SOURCE = Path.of("src", "test", "resources", "golden");

    private Golden() {
    }

    /** Asserts that each of {@code names} in {@code folder} has exactly the bytes of {@code golden/NAME}. */
    public static void assertMatches(Path folder, String golden, List<String> names) {
        for (String name : names) {
            assertMatches(folder.resolve(name), golden + "/" + name);
        }
    }

    /** Asserts that {@code actual} has exactly the bytes of the golden file {@code golden} (a path under golden/). */
    public static void assertMatches(Path actual, String golden) {
        try {
            // ISO-8859-1 maps every byte to one char: comparing the texts compares the bytes.
            String text = Files.readString(actual, StandardCharsets.ISO_8859_1);
            if (Boolean.getBoolean("golden.update")) {
                Path file = SOURCE.resolve(golden);
                Files.createDirectories(file.getParent());
                Files.writeString(file, text, StandardCharsets.ISO_8859_1);
                return;
            }
            String expected = text(golden);
            if (!text.equals(expected)) {
                throw new AssertionError(actual + " differs from golden/" + golden + " " + firstDifference(expected, text));
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The golden file {@code golden} (a path under golden/), its bytes as ISO-8859-1 text. */
    public static String text(String golden) {
        try (InputStream in = Golden.class.getResourceAsStream(ROOT + golden)) {
            if (in == null) {
                throw new AssertionError("no golden file golden/" + golden + " (write it with -Dgolden.update=true)");
            }
            return new String(in.readAllBytes(), StandardCharsets.ISO_8859_1);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** "at line N:" with the expected and actual lines, the first that differ. */
    static String firstDifference(String expected, String actual) {
        String[] want = expected.split("\n", -1);
        String[] got = actual.split("\n", -1);
        for (int i = 0; i < Math.max(want.length, got.length); i++) {
            String w = i < want.length ? want[i] : null;
            String g = i < got.length ? got[i] : null;
            if (w == null || !w.equals(g)) {
                return "at line " + (i + 1) + ":\n  expected: " + shown(w) + "\n  actual:   " + shown(g);
            }
        }
        throw new IllegalArgumentException("the texts are equal");
    }

    private static String shown(String line) {
        return line == null ? "(end of file)" : line.isEmpty() ? "(empty line)" : line;
    }
}
