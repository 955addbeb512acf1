package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;

/** What resume refuses (fitness no simulation gives, edited weights) and what it repairs (a lost stats.csv). */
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
        assertThat(result.exitCode()).as(result.out()).isEqualTo(Main.USAGE);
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
}
