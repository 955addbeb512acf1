package net.geneticreanimation.testing;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.stream.Stream;

/** Run folders in tests: copying them and comparing them byte for byte. */
public final class Folders {
    private Folders() {
    }

    /** The names of the files in {@code folder}, hidden ones included, sorted. */
    public static List<String> names(Path folder) {
        try (Stream<Path> files = Files.list(folder)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Asserts that both folders hold the same files with the same bytes. */
    public static void assertIdentical(Path actual, Path expected) {
        assertThat(names(actual)).as("files of " + actual).isEqualTo(names(expected));
        for (String name : names(expected)) {
            try {
                assertThat(Files.readAllBytes(actual.resolve(name))).as(name)
                        .isEqualTo(Files.readAllBytes(expected.resolve(name)));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
    }

    /** Copies the files of {@code from} into a new folder {@code to}. */
    public static Path copy(Path from, Path to) {
        try {
            Files.createDirectories(to);
            for (String name : names(from)) {
                Files.copy(from.resolve(name), to.resolve(name), StandardCopyOption.REPLACE_EXISTING);
            }
            return to;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
