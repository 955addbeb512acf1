package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.channels.ClosedByInterruptException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A write either replaces the whole file or changes nothing, and leaves no temporary file behind. */
class AtomicFilesTest {
    @TempDir
    Path temp;

    private long filesIn(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            return files.count();
        }
    }

    @Test
    void aWriteReplacesTheWholeFile() throws IOException {
        Path file = temp.resolve("stats.csv");
        AtomicFiles.write(file, "a much longer first version\n");
        AtomicFiles.write(file, "short\n");
        assertThat(file).hasContent("short\n");
        assertThat(filesIn(temp)).isOne();
    }

    @Test
    void anInterruptedWriteKeepsTheOldContentAndNoTemporaryFile() throws IOException {
        Path file = temp.resolve("stats.csv");
        AtomicFiles.write(file, "old\n");
        Thread.currentThread().interrupt();
        try {
            assertThatThrownBy(() -> AtomicFiles.write(file, "new\n")).isInstanceOf(ClosedByInterruptException.class);
        } finally {
            Thread.interrupted();
        }
        assertThat(file).hasContent("old\n");
        assertThat(filesIn(temp)).isOne();
    }

    @Test
    void aFailedWriteNamesTheFileAndTheReason() {
        Path file = temp.resolve("gone").resolve("stats.csv");
        assertThatThrownBy(() -> AtomicFiles.write(file, "text\n"))
                .isInstanceOf(IOException.class)
                .hasMessage(file + ": no such file or folder");
    }
}
