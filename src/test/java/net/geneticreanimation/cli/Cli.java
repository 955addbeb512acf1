package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;

/** Runs the real command line in-process and captures what it prints. */
record Cli(int exitCode, String out, String err) {
    static Cli run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out), new PrintWriter(err));
        return new Cli(code, out.toString(), err.toString());
    }

    /** Runs {@code args}, which must be refused as bad input: exit 2, {@code expected} as the one line, {@code unmade} not made. */
    static void assertRefusedInOneLine(String expected, Path unmade, String... args) {
        Cli result = run(args);

        assertThat(result.exitCode()).as(result.err()).isEqualTo(Main.USAGE);
        assertThat(result.err().strip()).isEqualTo(expected);
        assertThat(unmade).doesNotExist();
    }
}
