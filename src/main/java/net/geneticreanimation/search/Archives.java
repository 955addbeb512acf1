package net.geneticreanimation.search;

import java.nio.file.Path;

/**
 * Where a search that keeps an archive (novelty search, MAP-Elites) keeps it: one text per
 * generation, the archive after that generation was added, so that a resumed run reads what the
 * uninterrupted one held.
 */
public interface Archives {
    /** Keeps the archive after generation {@code generation}. */
    void saveArchive(int generation, String text);

    /** The archive kept after generation {@code generation}, with the file it came from (for messages). */
    Saved loadArchive(int generation);

    /** An archive's text and its file. */
    record Saved(Path file, String text) {
    }

    /** An archive that cannot be read: its message is one line, {@code file:line: problem}. */
    final class Unreadable extends RuntimeException {
        private final transient Path file;
        private final int line;
        private final String problem;

        public Unreadable(Path file, int line, String problem) {
            super(file + ":" + line + ": " + problem);
            this.file = file;
            this.line = line;
            this.problem = problem;
        }

        public Path file() {
            return file;
        }

        public int line() {
            return line;
        }

        public String problem() {
            return problem;
        }
    }
}
