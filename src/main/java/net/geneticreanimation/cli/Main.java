package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.ScopeType;
import picocli.CommandLine.Spec;

/**
 * The {@code genetic-reanimation} command. Only {@link #main} exits the JVM; everything else
 * returns exit codes: 0 success, 1 failure (including a replay that does not match under
 * {@code --check}), 2 bad usage or bad input file, 130 an evolution stopped by Ctrl-C.
 */
@Command(name = "genetic-reanimation",
        // Help, version and --verbose are declared here once; every command inherits them.
        scope = ScopeType.INHERIT,
        mixinStandardHelpOptions = true,
        versionProvider = Version.class,
        description = {"A 2D worm learns to move: a Hopfield-style brain evolved by a genetic algorithm, "
                + "simulated with jbox2d. A faithful recreation of the 2009 Umea project \"Genetic reanimation\".",
                "With no command, opens the viewer window (the gui command)."},
        subcommands = {GuiCommand.class, EvolveCommand.class, ReplayCommand.class, PlotCommand.class, ExperimentCommand.class,
                CompareOriginalCommand.class, BenchCommand.class,
                SoakCommand.class, ExamplesCommand.class,
                CommandLine.HelpCommand.class})
public final class Main implements Callable<Integer> {

    @Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--verbose", scope = ScopeType.INHERIT,
            description = "On an error, also print the stack trace.")
    boolean verbose;

    public static void main(String[] args) {
        // Numbers print the same everywhere (no Arabic-Indic digits, no decimal commas): the
        // printed figures and commands are read by scripts and pasted back.
        Locale.setDefault(Locale.Category.FORMAT, Locale.ROOT);
        int code;
        try {
            code = run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true));
        } catch (OutOfMemoryError e) {
            // Out of memory or of threads (the system's limit on them): one line, not a trace.
            System.err.println("genetic-reanimation: out of resources: " + e.getMessage()
                    + (String.valueOf(e.getMessage()).contains("thread")
                    ? "; the system cannot make that many threads: use fewer --threads"
                    : "; give Java more memory (java -Xmx...) or use smaller settings"));
            code = ExitCode.FAILURE;
        }
        System.exit(code);
    }

    /** Runs the command line with the given streams and returns the exit code. */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        int code = commandLine(out, err).execute(args);
        out.flush();
        err.flush();
        return code;
    }

    /** The whole command line, every command and its options, as {@link #run} parses and executes it. */
    static CommandLine commandLine(PrintWriter out, PrintWriter err) {
        CommandLine commandLine = new CommandLine(new Main());
        SettingsOptions.addSettingOptions(commandLine);
        commandLine.setOut(out);
        commandLine.setErr(err);
        StrictNumbers.install(commandLine);
        FileNames.install(commandLine);
        Failures.install(commandLine);
        return commandLine;
    }

    @Override
    public Integer call() throws InterruptedException {
        return GuiCommand.openWithDefaults(spec);
    }
}
