package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.function.Predicate;
import java.util.stream.Stream;
import net.geneticreanimation.io.Installation;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * {@code examples}: where the shipped evolved animals, settings files and the original's results
 * are (in the checkout, or wherever the package installed them), each with the command that
 * opens it, and where new runs go.
 */
@Command(name = "examples",
        description = {"List the examples that come with the program, each with the command that opens it: the "
                + "evolved animals of recordings/, the settings files of config/ (the defaults, an example experiment, "
                + "the study), the 2009 program's results of reference/; and name the folders new runs and creature cards "
                + "go into."})
public final class ExamplesCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        Installation installation = Installation.current();
        PrintWriter out = spec.commandLine().getOut();
        String program = Invocation.command();
        Optional<Path> examples = installation.examples().filter(folder -> Files.isDirectory(folder.resolve("recordings")));
        if (examples.isEmpty()) {
            spec.commandLine().getErr().println(spec.qualifiedName() + ": the examples are not installed beside this"
                    + " program" + installation.examples().map(folder -> " (no " + folder.resolve("recordings") + ")")
                    .orElse("") + "; they are the recordings/, config/ and reference/ folders of the source");
            return ExitCode.FAILURE;
        }
        Path folder = examples.get().toAbsolutePath();
        out.println("The examples of genetic-reanimation " + Version.current() + ", in " + folder + ":");
        out.println("Evolved animals (recordings/), to replay in the window:");
        List<Path> recordings = children(folder.resolve("recordings"), saved -> Files.isRegularFile(saved.resolve("best.txt")));
        int width = recordings.stream().mapToInt(saved -> saved.getFileName().toString().length()).max().orElse(0);
        for (Path saved : recordings) {
            out.printf("  %-" + width + "s %s replay %s%n", saved.getFileName(), program, word(saved.resolve("best.txt")));
        }
        out.println("Settings files (config/): every setting with its default, an example experiment, the study:");
        for (Path settings : children(folder.resolve("config"), file -> file.toString().endsWith(".properties"))) {
            out.println("  " + word(settings));
        }
        Path reference = folder.resolve("reference").resolve("original-random200.txt");
        if (Files.isRegularFile(reference)) {
            out.println("The 2009 program's 200 random genomes (reference/), each worm measured:");
            out.println("  " + program + " replay " + word(reference) + " --headless --all");
        }
        out.println("New runs go under " + installation.runs().toAbsolutePath() + " unless --out names a folder.");
        out.println("Creature cards exported from the window go into " + installation.cards().toAbsolutePath()
                + ", which File > Gallery shows beside the recordings (docs/cards.md).");
        return ExitCode.OK;
    }

    /** The entries of {@code folder} that {@code filter} accepts, by name; none if it is missing. */
    private static List<Path> children(Path folder, Predicate<Path> filter) throws IOException {
        if (!Files.isDirectory(folder)) {
            return List.of();
        }
        try (Stream<Path> entries = Files.list(folder)) {
            return entries.filter(filter).sorted().toList();
        }
    }

    private static String word(Path path) {
        return GenerationReport.shellWord(path.toString());
    }
}
