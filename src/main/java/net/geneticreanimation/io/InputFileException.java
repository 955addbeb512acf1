package net.geneticreanimation.io;

import java.nio.file.Path;

/**
 * A file the user gave cannot be used. Its message is one line, {@code file:line: problem}
 * (or {@code file: problem} when no line applies), fit to show the user as it is.
 */
public final class InputFileException extends Exception {
    private final transient Path file;
    private final int line;
    private final String problem;

    /** @param line 1-based line number, or 0 if the problem is not on one line */
    public InputFileException(Path file, int line, String problem) {
        super(file + (line > 0 ? ":" + line : "") + ": " + problem);
        this.file = file;
        this.line = line;
        this.problem = problem;
    }

    public InputFileException(Path file, int line, String problem, Throwable cause) {
        this(file, line, problem);
        initCause(cause);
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
