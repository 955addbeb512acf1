package net.geneticreanimation.cli;

/**
 * The program's exit codes, in one place below every command (so that no command reaches up to
 * {@link Main} for them): 0 done, 1 a failure, 2 bad input or usage, 130 stopped by Ctrl-C.
 */
public final class ExitCode {
    public static final int OK = 0;
    public static final int FAILURE = 1;
    public static final int USAGE = 2;
    /** Stopped by Ctrl-C: 128 + SIGINT, as shells report it. */
    public static final int INTERRUPTED = 130;

    private ExitCode() {
    }
}
