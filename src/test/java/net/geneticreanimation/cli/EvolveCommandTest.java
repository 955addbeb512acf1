package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.stream.Stream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.sim.Trial;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class EvolveCommandTest {
    @TempDir
    static Path dir;
    private static Path oneThread;
    private static Path twoThreads;
    private static Result firstRun;

    @BeforeAll
    static void evolveTheSameSeedOnOneAndTwoThreads() {
        oneThread = dir.resolve("one");
        twoThreads = dir.resolve("two");
        firstRun = run("evolve", "--seed", "7", "--generations", "3", "--threads", "1", "--out", oneThread.toString());
        assertThat(firstRun.exitCode()).as(firstRun.err()).isZero();
        SmallRuns.evolve("--seed", "7", "--generations", "3", "--threads", "2").into(twoThreads);
    }

    private static List<String> fileNames(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void writesTheRunFolder() throws IOException {
        assertThat(fileNames(oneThread)).containsExactly("best-0.txt", "best-1.txt", "best-2.txt",
                "generation-0.txt", "generation-1.txt", "generation-2.txt", "run.lock", "run.properties", "stats.csv");
    }

    @Test
    void oneAndTwoThreadsGiveByteIdenticalFolders() throws IOException {
        for (String name : fileNames(oneThread)) {
            assertThat(Files.readAllBytes(twoThreads.resolve(name))).as(name).isEqualTo(Files.readAllBytes(oneThread.resolve(name)));
        }
    }

    @Test
    void theSameSeedTwiceGivesIdenticalFilesAndAnotherSeedDoesNot() throws IOException {
        Path again = dir.resolve("again");
        Path other = dir.resolve("other");
        SmallRuns.evolve("--seed", "7", "--generations", "2").into(again);
        SmallRuns.evolve("--seed", "8", "--generations", "2").into(other);
        assertThat(Files.readString(again.resolve("generation-1.txt"))).isEqualTo(Files.readString(oneThread.resolve("generation-1.txt")));
        assertThat(Files.readString(other.resolve("generation-1.txt"))).isNotEqualTo(Files.readString(oneThread.resolve("generation-1.txt")));
    }

    @Test
    void everyIndividualOfEveryGenerationReplaysToItsRecordedFitnessExactly() throws Exception {
        for (int g = 0; g < 3; g++) {
            Path file = oneThread.resolve("generation-" + g + ".txt");
            int size = PopulationFile.read(file, Blueprint.ORIGINAL.genomeLength()).size();
            for (int i = 0; i < size; i++) {
                SavedGenome saved = SavedGenome.load(file, Optional.of(i), Optional.empty());
                double replayed = Trial.evaluate(saved.genome(), saved.config().physics(), saved.config().blueprint(), saved.config().lifespan()).fitness();
                assertThat(replayed).as(file + " #" + i).isEqualTo(saved.recordedFitness());
            }
        }
    }

    @Test
    void replayCheckConfirmsEveryBestGenome() {
        for (int g = 0; g < 3; g++) {
            Result replay = run("replay", oneThread.resolve("best-" + g + ".txt").toString(), "--headless", "--check");
            assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
            assertThat(replay.out()).contains("exact match");
        }
    }

    @Test
    void replayTraceWritesEveryStepAndNamesTheGait() throws IOException {
        Path trace = dir.resolve("trace.csv");
        Result replay = run("replay", oneThread.resolve("best-2.txt").toString(), "--headless", "--trace", trace.toString());
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        assertThat(replay.out()).containsPattern("gait: (rolling|hop-rolling|leaping|peristaltic|crawling|twitching) \\(");
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines).hasSize(4001);
        assertThat(lines.get(0)).startsWith("step,fitness,x0,y0,angle0,").endsWith(",x4,y4,angle4,gap0,gap1,gap2,gap3,work_px");
        assertThat(lines.get(4000)).startsWith("4000," + firstRunBestFitness() + ",");
        // The original's joint is a 10 px rod between the facing ends: every gap stays 10 px long.
        String[] last = lines.get(4000).split(",");
        for (int gap = 0; gap < 4; gap++) {
            assertThat(Double.parseDouble(last[last.length - 5 + gap])).isCloseTo(10.0,
                    org.assertj.core.api.Assertions.within(0.1));
        }
    }

    private static String firstRunBestFitness() throws IOException {
        String individual = Files.readAllLines(oneThread.resolve("best-2.txt")).get(5);
        return individual.substring(0, individual.indexOf(' '));
    }

    @Test
    void replayCheckFailsWhenTheRecordedFitnessIsWrong() throws IOException {
        Path folder = dir.resolve("tampered");
        Files.createDirectories(folder);
        Files.copy(oneThread.resolve("run.properties"), folder.resolve("run.properties"));
        List<String> lines = Files.readAllLines(oneThread.resolve("best-2.txt"));
        String individual = lines.get(5);
        lines.set(5, "1.5" + individual.substring(individual.indexOf(' ')));
        Files.write(folder.resolve("best-2.txt"), lines);
        Result replay = run("replay", folder.resolve("best-2.txt").toString(), "--headless", "--check");
        assertThat(replay.exitCode()).isEqualTo(1);
        assertThat(replay.out()).contains("MISMATCH");
    }

    @Test
    void maxFitnessNeverDecreases() throws IOException {
        List<String> lines = Files.readAllLines(oneThread.resolve("stats.csv"));
        assertThat(lines.get(0)).isEqualTo("generation,min,mean,max,failed");
        double previous = Double.NEGATIVE_INFINITY;
        for (String line : lines.subList(1, lines.size())) {
            double max = Double.parseDouble(line.split(",")[3]);
            assertThat(max).isGreaterThanOrEqualTo(previous);
            previous = max;
        }
        assertThat(lines).hasSize(4);
    }

    @Test
    void runPropertiesRecordsEverySettingTheSeedAndTheVersion() throws IOException {
        String properties = Files.readString(oneThread.resolve("run.properties"));
        for (Setting setting : Setting.values()) {
            assertThat(properties).contains("\n" + setting.key() + "=");
        }
        assertThat(properties).contains("\nseed=7\n").contains("\nversion=" + Version.current() + "\n");
    }

    @Test
    void printsOneLinePerGenerationAndHowToReplay() {
        assertThat(firstRun.out().lines().filter(l -> l.startsWith("generation ")).count()).isEqualTo(3);
        assertThat(firstRun.out()).contains("evals/s").contains("replay " + oneThread.resolve("best-2.txt"));
    }

    @Test
    void startsFromAPopulationFileOfTheOriginalProgram() throws IOException {
        String weights = "0.25 -0.5 0.75 -1.0 1.0 ".repeat(5);
        String original = "#   populationeSize\n#   genotypeSize\n# * fitness genotype\n3\n25\n"
                + "412.3779 " + weights + "\nNaN " + weights + "\n-3.5 " + weights + "\n";
        Path from = dir.resolve("original-generation-9.txt");
        Files.writeString(from, original);
        Path out = dir.resolve("from");
        Result run = run("evolve", "--from", from.toString(), "--generations", "2", "--lifespan", "300", "--out", out.toString());
        assertThat(run.exitCode()).as(run.err()).isZero();
        assertThat(Files.readString(out.resolve("initial-population.txt"))).isEqualTo(original);
        assertThat(Files.readString(out.resolve("run.properties"))).contains("\npopulation=3\n");
        List<String> generation0 = Files.readAllLines(out.resolve("generation-0.txt"));
        assertThat(generation0.get(3)).isEqualTo("3");
        assertThat(generation0.get(5)).endsWith(" " + weights);
        assertThat(generation0.get(6)).doesNotStartWith("NaN");
    }
}
