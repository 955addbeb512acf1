package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;

/** What resume refuses (fitness no simulation gives, edited weights), what it repairs (a lost stats.csv) and what it says. */
class ResumeChecksTest {
    private static final int GENERATIONS = 5;

    @RegisterExtension
    static final SmallRuns.Evolved RUN = SmallRuns.evolved(SmallRuns.config(GENERATIONS, 4, 40, 12));

    @TempDir
    Path temp;

    /** A copy of the run as a stop after generation 2 leaves it. */
    private Path stoppedAfterTwo(String name) {
        return RUN.stoppedAfter(2, temp.resolve(name));
    }

    /** Replaces token {@code token} of individual {@code individual}'s line in {@code file}. */
    private static void edit(Path file, int individual, int token, String value) throws Exception {
        List<String> lines = new ArrayList<>(Files.readAllLines(file, StandardCharsets.ISO_8859_1));
        int index = PopulationFile.FIRST_INDIVIDUAL_LINE - 1 + individual;
        String[] tokens = lines.get(index).split(" ");
        tokens[token] = value;
        lines.set(index, String.join(" ", tokens) + " ");
        Files.writeString(file, String.join("\n", lines) + "\n", StandardCharsets.ISO_8859_1);
    }

    private static void assertRefused(Path folder, String message) throws Exception {
        List<String> before = net.geneticreanimation.run.Soak.names(folder);
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).as(result.out()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).contains(message);
        assertThat(net.geneticreanimation.run.Soak.names(folder)).isEqualTo(before);
    }

    @Test
    void aFitnessNoLifeCanScoreIsRefused() throws Exception {
        Path folder = stoppedAfterTwo("impossible");
        Path last = folder.resolve(RunFolder.generationFileName(2));
        edit(last, 0, 0, "1.0E308");
        edit(last, 1, 0, "1.0E308");
        assertRefused(folder, last + ":" + PopulationFile.FIRST_INDIVIDUAL_LINE
                + ": records fitness 1.0E308, which no life of 40 steps can score");
    }

    @Test
    void anEditedWeightIsFoundBySimulatingTheLastGenerationAgain() throws Exception {
        Path folder = stoppedAfterTwo("edited");
        Path last = folder.resolve(RunFolder.generationFileName(2));
        String weight = Files.readAllLines(last).get(PopulationFile.FIRST_INDIVIDUAL_LINE).split(" ")[3];
        edit(last, 1, 3, weight.equals("0.5") ? "-0.5" : "0.5");
        assertRefused(folder, last + ":" + (PopulationFile.FIRST_INDIVIDUAL_LINE + 1) + ": records fitness ");
    }

    /** Swaps the lines of individuals {@code a} and {@code b} in {@code file}: each keeps its own fitness. */
    private static void swap(Path file, int a, int b) throws Exception {
        List<String> lines = new ArrayList<>(Files.readAllLines(file, StandardCharsets.ISO_8859_1));
        java.util.Collections.swap(lines, PopulationFile.FIRST_INDIVIDUAL_LINE - 1 + a,
                PopulationFile.FIRST_INDIVIDUAL_LINE - 1 + b);
        Files.writeString(file, String.join("\n", lines) + "\n", StandardCharsets.ISO_8859_1);
    }

    @Test
    void swappedLinesInTheLastCompleteGenerationAreRefused() throws Exception {
        Path folder = stoppedAfterTwo("swapped");
        Path last = folder.resolve(RunFolder.generationFileName(2));
        swap(last, 1, 2);
        assertRefused(folder, last + ":" + (PopulationFile.FIRST_INDIVIDUAL_LINE + 1) + ": holds the individual that"
                + " breeding generation-1.txt puts on line " + (PopulationFile.FIRST_INDIVIDUAL_LINE + 2)
                + ": lines were moved");

        // Generation 0 is checked against the run's start, the seed's random population here.
        Path first = RUN.stoppedAfter(0, temp.resolve("swapped-first"));
        swap(first.resolve(RunFolder.generationFileName(0)), 0, 3);
        assertRefused(first, first.resolve(RunFolder.generationFileName(0)) + ":" + PopulationFile.FIRST_INDIVIDUAL_LINE
                + ": holds the individual that the seed's random population puts on line "
                + (PopulationFile.FIRST_INDIVIDUAL_LINE + 3));
    }

    @Test
    void aLostStatsFileIsRebuiltFromTheGenerationFilesAndNoGenerationIsLost() throws Exception {
        Path folder = stoppedAfterTwo("lost-stats");
        Files.delete(folder.resolve(RunFolder.STATS));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains("Note: stats.csv was missing; rebuilt from generation files 0..2")
                .contains("at generation 3 of 5");
        RUN.assertResumedTo(folder);
    }

    @Test
    void aFinishedRunThatLostItsStatsFileGetsItBack() throws Exception {
        Path folder = RUN.copy(temp.resolve("finished"));
        Files.delete(folder.resolve(RunFolder.STATS));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(StatsFile.read(folder.resolve(RunFolder.STATS), GENERATIONS)).hasSize(GENERATIONS);
        RUN.assertResumedTo(folder);
    }

    // Moved here from ResumeCommandTest: what evolve --resume says besides evolving.
    @Test
    void resumingAFinishedRunSaysSoAndChangesNothing() throws Exception {
        Path folder = SmallRuns.run(SmallRuns.config(3, 3, 10, 2), temp.resolve("done"));
        String stats = Files.readString(folder.resolve(RunFolder.STATS));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).isZero();
        assertThat(result.out()).contains("The run in " + folder + " is already complete (3 generations).");
        assertThat(Files.readString(folder.resolve(RunFolder.STATS))).isEqualTo(stats);
    }

    @Test
    void aRunBegunByAnotherVersionIsResumedWithANote() throws Exception {
        Path folder = SmallRuns.run(SmallRuns.config(3, 3, 10, 2), temp.resolve("old"));
        Files.delete(folder.resolve(RunFolder.bestFileName(2)));
        Files.delete(folder.resolve(RunFolder.generationFileName(2)));
        Path stats = folder.resolve(RunFolder.STATS);
        Files.writeString(stats, Files.readString(stats).replaceAll("(?m)^2,.*\n", ""));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).isZero();
        assertThat(result.out()).contains("\nNote: version " + SmallRuns.VERSION + " began this run and this is version "
                + Version.current() + ";");
        assertThat(result.out()).contains("Resuming " + folder + " at generation 2 of 3");
    }

    @Test
    void anInterruptedEvolveExitsWith130AndPrintsTheResumeCommand() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("interrupted run"));
        AtomicReference<GeneticReanimation.Result> result = new AtomicReference<>();
        Thread evolve = new Thread(() -> result.set(GeneticReanimation.run("evolve", "--out", folder.toString(),
                "--generations", "500", "--population", "3", "--lifespan", "20", "--threads", "1")));
        evolve.start();
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.generationFileName(2), evolve::isAlive)).isTrue();
        evolve.interrupt();
        evolve.join();

        assertThat(result.get().exitCode()).isEqualTo(ExitCode.INTERRUPTED);
        assertThat(result.get().out()).containsPattern("Stopped: generations 0\\.\\.\\d+ are complete in " + folder
                + "; continue it with:\n  genetic-reanimation evolve --resume '" + folder + "'\n$");
        assertThat(result.get().err()).isEmpty();
    }

    @Test
    void theResumeCommandQuotesAFolderForTheShellOnlyWhenNeeded() {
        assertThat(GenerationReport.shellWord("runs/run-20261214-seed7")).isEqualTo("runs/run-20261214-seed7");
        assertThat(GenerationReport.shellWord("my runs/it's")).isEqualTo("'my runs/it'\\''s'");
    }
}
