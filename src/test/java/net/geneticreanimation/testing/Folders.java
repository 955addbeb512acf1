package net.geneticreanimation.testing;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import net.geneticreanimation.run.Soak;

/** Run folders in tests: copying them and comparing them byte for byte. */
public final class Folders {
    private Folders() {
    }

    /** Asserts that both folders hold the same files (hidden ones included) with the same bytes. */
    public static void assertIdentical(Path actual, Path expected) {
        try {
            assertThat(Soak.differences(actual, expected)).as("files differing between " + actual + " and " + expected)
                    .isEmpty();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Copies the files of {@code from} into a new folder {@code to}. */
    public static Path copy(Path from, Path to) {
        try {
            Files.createDirectories(to);
            for (String name : Soak.names(from)) {
                Files.copy(from.resolve(name), to.resolve(name), StandardCopyOption.REPLACE_EXISTING);
            }
            return to;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
