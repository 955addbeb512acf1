package net.geneticreanimation.io;

/**
 * A setting's value is malformed or out of range. The message is one line,
 * {@code origin: problem}, where the origin is {@code file:line} or {@code --option}.
 */
public final class InvalidSettingException extends Exception {
    private final String origin;

    public InvalidSettingException(String origin, String problem) {
        super(origin + ": " + problem);
        this.origin = origin;
    }

    /** Where the value came from: {@code file:line} or {@code --option}. */
    public String origin() {
        return origin;
    }

    /** Whether the value came from the command line rather than a file. */
    public boolean fromCommandLine() {
        return origin.startsWith("--");
    }
}
