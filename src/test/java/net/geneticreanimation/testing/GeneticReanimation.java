package net.geneticreanimation.testing;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.ClosedWatchServiceException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardWatchEventKinds;
import java.nio.file.WatchService;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import net.geneticreanimation.cli.ExitCode;
import net.geneticreanimation.cli.Main;

/**
 * The program as tests run it: in this JVM through {@link Main#run}, capturing what it prints
 * (the one in-process harness), or as a real separate process.
 */
public final class GeneticReanimation {
    private GeneticReanimation() {
    }

    /** What a command printed and returned. */
    public record Result(int exitCode, String out, String err) {
    }

    /** {@code command}, then {@code settings}, then {@code more}: a test's fixed options with a call's own. */
    public static String[] args(String command, String[] settings, String... more) {
        List<String> args = new ArrayList<>(List.of(command));
        args.addAll(List.of(settings));
        args.addAll(List.of(more));
        return args.toArray(String[]::new);
    }

    /** Runs the command line in this JVM. */
    public static Result run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out), new PrintWriter(err));
        return new Result(code, out.toString(), err.toString());
    }

    /**
     * Runs {@code args}, which must be refused as bad input: exit 2, {@code expected} as the one
     * line printed, {@code unmade} not made.
     */
    public static void assertRefusedInOneLine(String expected, Path unmade, String... args) {
        Result result = run(args);

        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).isEqualTo(expected);
        assertThat(unmade).doesNotExist();
    }

    /** The command line for a separate JVM running {@link Main} with this test's class path. */
    public static List<String> javaCommand(String... args) {
        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.add("-cp");
        command.add(System.getProperty("java.class.path"));
        command.add(Main.class.getName());
        command.addAll(List.of(args));
        return command;
    }

    /** Starts the command line as a separate process, its output going to files in {@code logs}. */
    public static Process start(Path logs, String... args) throws IOException {
        return start(logs, javaCommand(args));
    }

    /** Starts {@code command} as a separate process, its output going to files in {@code logs}. */
    public static Process start(Path logs, List<String> command) throws IOException {
        Files.createDirectories(logs);
        return new ProcessBuilder(command)
                .redirectOutput(logs.resolve("out.txt").toFile())
                .redirectError(logs.resolve("err.txt").toFile())
                .start();
    }

    /**
     * Waits, woken by the file system rather than a clock, until {@code file} exists in
     * {@code folder} (which must exist) or what writes it is no longer {@code running}.
     *
     * @return whether the file exists
     */
    public static boolean awaitFile(Path folder, String file, BooleanSupplier running)
            throws IOException, InterruptedException {
        try (WatchService watcher = folder.getFileSystem().newWatchService()) {
            folder.register(watcher, StandardWatchEventKinds.ENTRY_CREATE);
            while (!Files.exists(folder.resolve(file))) {
                if (!running.getAsBoolean()) {
                    return Files.exists(folder.resolve(file));
                }
                // The time-out only re-checks whether the writer still runs; nothing depends on it.
                var key = watcher.poll(1, TimeUnit.SECONDS);
                if (key != null) {
                    key.pollEvents();
                    key.reset();
                }
            }
            return true;
        } catch (ClosedWatchServiceException e) {
            return Files.exists(folder.resolve(file));
        }
    }
}
