package net.geneticreanimation.run;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static net.geneticreanimation.testing.Folders.copy;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.atomic.AtomicInteger;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;

/**
 * Resuming from every state a crash can leave. The folder is written per generation as
 * generation file, best file, stats.csv (each atomically, through a temporary file), so a kill
 * leaves one of the states built here from an uninterrupted run; each must resume to the
 * uninterrupted run's exact bytes.
 */
class ResumeTest {
    private static final RunConfig CONFIG = SmallRuns.config(6, 4, 60, 11);

    @RegisterExtension
    static final SmallRuns.Evolved RUN = SmallRuns.evolved(CONFIG);

    @TempDir
    Path temp;

    private static void resume(Path folder) throws Exception {
        ResumePoint point = ResumePoint.read(folder);
        new EvolutionRun(RunStart.saved(point), 2).evolve(new EvolutionRun.Observer() {
        });
    }

    /** The uninterrupted folder as a kill after generation {@code last} was complete leaves it. */
    private Path crashedAfter(int last, String name) {
        return RUN.stoppedAfter(last, temp.resolve(name));
    }

    @Test
    void aKillBeforeGenerationZeroIsCompleteStartsAgain() throws Exception {
        Path folder = crashedAfter(-1, "before-0");
        resume(folder);
        RUN.assertResumedTo(folder);
    }

    @Test
    void aKillBetweenGenerationAndBestFileDiscardsTheHalfGeneration() throws Exception {
        Path folder = crashedAfter(2, "half");
        Files.copy(RUN.folder().resolve(RunFolder.generationFileName(3)), folder.resolve(RunFolder.generationFileName(3)));
        assertThat(ResumePoint.read(folder).nextGeneration()).isEqualTo(3);
        resume(folder);
        RUN.assertResumedTo(folder);
    }

    @Test
    void aKillBeforeStatsLineDiscardsTheGenerationAndBestFiles() throws Exception {
        Path folder = crashedAfter(2, "no-stats-line");
        for (String name : List.of(RunFolder.generationFileName(3), RunFolder.bestFileName(3))) {
            Files.copy(RUN.folder().resolve(name), folder.resolve(name));
        }
        resume(folder);
        RUN.assertResumedTo(folder);
    }

    @Test
    void aKillMidWriteLeavesOnlyATemporaryFileWhichResumeRemoves() throws Exception {
        Path folder = crashedAfter(3, "temporary");
        Files.writeString(folder.resolve(".stats.csv.tmp"), "generation,min,mean,max,failed\n0,-1");
        Files.writeString(folder.resolve(".generation-4.txt.tmp"), "#   populationeSize\n");
        Files.writeString(folder.resolve(".run.properties.tmp"), "seed=");
        resume(folder);
        RUN.assertResumedTo(folder);
    }

    @Test
    void filesThatAreNotTheRunsOwnAreLeftAlone() throws Exception {
        Path folder = crashedAfter(3, "foreign");
        Files.writeString(folder.resolve(".notes.tmp"), "mine");
        Files.writeString(folder.resolve("generation-4.txt.bak"), "mine");
        resume(folder);
        Files.delete(folder.resolve(".notes.tmp"));
        Files.delete(folder.resolve("generation-4.txt.bak"));
        RUN.assertResumedTo(folder);
    }

    @Test
    void aMissingBestFileOfTheLastCompleteGenerationIsRewritten() throws Exception {
        Path folder = crashedAfter(4, "no-best");
        Files.delete(folder.resolve(RunFolder.bestFileName(4)));
        resume(folder);
        RUN.assertResumedTo(folder);
    }

    @Test
    void resumingAFinishedRunChangesNothing() throws Exception {
        Path folder = RUN.copy(temp.resolve("finished"));
        ResumePoint point = ResumePoint.read(folder);
        assertThat(point.finished()).isTrue();
        resume(folder);
        RUN.assertResumedTo(folder);
    }

    @Test
    void aRunStoppedByInterruptAtAnyGenerationResumesToTheSameBytes() throws Exception {
        for (int stopAfter : new int[] {0, 2, 4}) {
            Path folder = temp.resolve("stopped-" + stopAfter);
            RunFolder runFolder = RunFolder.create(folder, CONFIG, SmallRuns.VERSION);
            EvolutionRun run = new EvolutionRun(RunStart.fresh(CONFIG, runFolder), 2);
            assertThatThrownBy(() -> run.evolve(stopAfter(stopAfter)))
                    .isInstanceOf(InterruptedException.class);
            Thread.interrupted();
            assertThat(ResumePoint.read(folder).nextGeneration()).isEqualTo(stopAfter + 1);
            resume(folder);
            RUN.assertResumedTo(folder);
        }
    }

    /** An observer that interrupts the run thread once generation {@code number} is written. */
    static EvolutionRun.Observer stopAfter(int number) {
        return new EvolutionRun.Observer() {
            @Override
            public void generationDone(Generation generation) {
                if (generation.number() == number) {
                    Thread.currentThread().interrupt();
                }
            }
        };
    }

    @Test
    void aRunFromAFileResumesFromItsCopyWhenGenerationZeroWasNotFinished() throws Exception {
        SplittableRandom random = new SplittableRandom(5);
        List<Genome> start = List.of(Genome.random(Blueprint.ORIGINAL.genomeLength(), random), Genome.random(Blueprint.ORIGINAL.genomeLength(), random),
                Genome.random(Blueprint.ORIGINAL.genomeLength(), random), Genome.random(Blueprint.ORIGINAL.genomeLength(), random));
        Path expected = SmallRuns.run(CONFIG, temp.resolve("from-file"), start);
        Path folder = copy(expected, temp.resolve("from-file-crashed"));
        try (var files = Files.list(folder)) {
            for (Path file : files.toList()) {
                String name = file.getFileName().toString();
                if (!name.equals(RunFolder.SETTINGS) && !name.equals(RunFolder.INITIAL_POPULATION)) {
                    Files.delete(file);
                }
            }
        }
        assertThat(ResumePoint.read(folder).startPopulation()).contains(start);
        resume(folder);
        assertIdentical(folder, expected);
    }

    @Test
    void resumeCallsTheObserverForTheRemainingGenerationsOnly() throws Exception {
        Path folder = crashedAfter(3, "observed");
        ResumePoint point = ResumePoint.read(folder);
        AtomicInteger first = new AtomicInteger(-1);
        AtomicInteger count = new AtomicInteger();
        new EvolutionRun(RunStart.saved(point), 1).evolve(new EvolutionRun.Observer() {
            @Override
            public void generationDone(Generation generation) {
                first.compareAndSet(-1, generation.number());
                count.incrementAndGet();
            }
        });
        assertThat(first.get()).isEqualTo(4);
        assertThat(count.get()).isEqualTo(CONFIG.generations() - 4);
    }

    @Test
    void aStatsLineThatContradictsItsGenerationFileIsRefused() throws Exception {
        Path folder = crashedAfter(3, "tampered");
        Path stats = folder.resolve(RunFolder.STATS);
        List<String> lines = Files.readAllLines(stats);
        String last = lines.get(4);
        lines.set(4, last.substring(0, last.lastIndexOf(',')) + ",3");
        Files.write(stats, lines);
        assertThatThrownBy(() -> ResumePoint.read(folder))
                .isInstanceOf(InputFileException.class)
                .hasMessage(stats + ":5: does not match generation-3.txt, which gives '" + last + "'");
    }

    @Test
    void aMissingGenerationFileIsRefused() throws Exception {
        Path folder = crashedAfter(3, "missing");
        Files.delete(folder.resolve(RunFolder.generationFileName(3)));
        assertThatThrownBy(() -> ResumePoint.read(folder))
                .isInstanceOf(InputFileException.class)
                .hasMessage(folder.resolve(RunFolder.generationFileName(3)) + ": no such file");
    }

    @Test
    void aGenerationFileOfAnotherPopulationSizeIsRefused() throws Exception {
        Path folder = crashedAfter(3, "other-size");
        Files.copy(RUN.folder().resolve(RunFolder.bestFileName(3)), folder.resolve(RunFolder.generationFileName(3)),
                java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        assertThatThrownBy(() -> ResumePoint.read(folder))
                .isInstanceOf(InputFileException.class)
                .hasMessageEndingWith("generation-3.txt:4: holds 1 individuals but the run's population is 4");
    }

    @Test
    void aRunPropertiesThatLacksASettingIsRefused() throws Exception {
        Path folder = crashedAfter(3, "lacking");
        Path settings = folder.resolve(RunFolder.SETTINGS);
        String text = Files.readString(settings).replaceAll("(?m)^seed=.*\n", "");
        Files.writeString(settings, text);
        assertThatThrownBy(() -> ResumePoint.read(folder))
                .isInstanceOf(InputFileException.class)
                .hasMessage(settings + ": lacks 'seed', which a run's settings must hold");
    }

    @Test
    void aSavedStartIsCheckedBeforeAnythingInItsFolderChanges() throws Exception {
        Path folder = crashedAfter(2, "moved-lines");
        Path cutShort = folder.resolve(RunFolder.bestFileName(3));
        Files.copy(RUN.folder().resolve(RunFolder.bestFileName(3)), cutShort);
        Path last = folder.resolve(RunFolder.generationFileName(2));
        List<String> lines = new java.util.ArrayList<>(Files.readAllLines(last, StandardCharsets.ISO_8859_1));
        java.util.Collections.swap(lines, PopulationFile.FIRST_INDIVIDUAL_LINE - 1,
                PopulationFile.FIRST_INDIVIDUAL_LINE);
        Files.writeString(last, String.join("\n", lines) + "\n", StandardCharsets.ISO_8859_1);

        assertThatThrownBy(() -> resume(folder)).isInstanceOf(InputFileException.class)
                .hasMessageContaining(last + ":" + PopulationFile.FIRST_INDIVIDUAL_LINE + ": holds the individual that"
                        + " breeding generation-1.txt puts on line " + (PopulationFile.FIRST_INDIVIDUAL_LINE + 1));
        assertThat(cutShort).as("the cut-short generation's file, removed only once the check passed").exists();
    }

    @Test
    void aFolderWithoutRunPropertiesIsNotARun() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("empty"));
        assertThatThrownBy(() -> ResumePoint.read(folder))
                .isInstanceOf(InputFileException.class)
                .hasMessage(folder + ": is not a run folder: it has no run.properties");
    }

    @Test
    void statsWithMoreGenerationsThanTheSettingsAreRefused() throws Exception {
        Path folder = RUN.copy(temp.resolve("too-many"));
        Path stats = folder.resolve(RunFolder.STATS);
        Files.writeString(stats, Files.readString(stats) + "6,1,1,1,0\n", StandardCharsets.UTF_8);
        assertThatThrownBy(() -> ResumePoint.read(folder))
                .isInstanceOf(InputFileException.class)
                .hasMessage(stats + ":8: holds more generations than the 6 that run.properties sets");
    }

    @Test
    void aFolderThatChangedSinceItWasReadIsNotTouched() throws Exception {
        Path folder = crashedAfter(2, "changed");
        ResumePoint point = ResumePoint.read(folder);
        Files.copy(RUN.folder().resolve(RunFolder.STATS), folder.resolve(RunFolder.STATS),
                java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        assertThatThrownBy(() -> new EvolutionRun(RunStart.saved(point), 1).evolve(new EvolutionRun.Observer() {
        })).isInstanceOf(IOException.class).hasMessage(folder + ": the run changed since it was read; read it again");
    }

    @Test
    @SuppressWarnings("try") // the claim is held for its scope
    void aFolderThisProgramIsAlreadyWritingIsNotResumedTwice() throws Exception {
        Path folder = crashedAfter(2, "claimed");
        ResumePoint point = ResumePoint.read(folder);
        try (RunClaim claim = RunClaim.take(point.folder())) {
            assertThatThrownBy(() -> new EvolutionRun(RunStart.saved(point), 1).evolve(new EvolutionRun.Observer() {
            })).isInstanceOf(RunClaim.Busy.class).hasMessage(folder + ": this program is already writing this run");
        }
        assertThat(ResumePoint.read(folder).nextGeneration()).isEqualTo(3);
    }
}
