package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A broken simulation is reported, on the console and in every file, and survives a resume as
 * the failure it was. (Within the allowed settings no simulation has been seen to break, see
 * BrokenPhysicsTest, so the generation here is made by hand.)
 */
class FailedCreatureReportTest {
    private static final RunConfig CONFIG = SmallRuns.config(5, 3, 10, 4);

    @TempDir
    Path temp;

    private static Generation withFailures() {
        SplittableRandom random = new SplittableRandom(8);
        return new Generation(0, List.of(
                new Individual(Genome.random(Blueprint.ORIGINAL.genomeLength(), random), Score.failure()),
                new Individual(Genome.random(Blueprint.ORIGINAL.genomeLength(), random), Score.of(12.5)),
                new Individual(Genome.random(Blueprint.ORIGINAL.genomeLength(), random), Score.failure())));
    }

    @Test
    void theConsoleNamesEachFailedIndividual() {
        StringWriter out = new StringWriter();
        GenerationReport report = new GenerationReport(new PrintWriter(out), new PrintWriter(new StringWriter()), CONFIG);
        report.generationStarted(0, 3);
        report.generationDone(withFailures());
        assertThat(out.toString()).contains("failed 2")
                .endsWith("  broken simulations (scored -1.0E9): #0, #2 of generation-0.txt\n");
    }

    @Test
    void theFilesRecordTheFailuresAndAResumeReadsThemBackAsFailures() throws Exception {
        Path directory = temp.resolve("run");
        RunFolder folder = RunFolder.create(directory, CONFIG, SmallRuns.VERSION);
        folder.record(withFailures());
        assertThat(Files.readAllLines(directory.resolve(RunFolder.STATS))).containsExactly(
                StatsFile.HEADER, "0,12.5,12.5,12.5,2");
        assertThat(Files.readString(directory.resolve(RunFolder.generationFileName(0)))).contains("\n-1.0E9 ");

        Generation read = ResumePoint.read(directory).lastComplete().orElseThrow();
        assertThat(read.individuals()).extracting(i -> i.score().failed()).containsExactly(true, false, true);
        assertThat(read).isEqualTo(withFailures());
    }
}
