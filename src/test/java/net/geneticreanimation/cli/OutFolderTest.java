package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code --out} writes only into a new, empty or half-created run folder; resume removes only the run's own files. */
class OutFolderTest {
    @TempDir
    Path temp;

    private static GeneticReanimation.Result evolve(String out) {
        return GeneticReanimation.run("evolve", "--generations", "2", "--lifespan", "20", "--population", "4",
                "--out", out);
    }

    @Test
    void aFolderOfOtherFilesIsRefusedAndLeftAlone() throws Exception {
        Path mine = Files.createDirectories(temp.resolve("mine"));
        Files.writeString(mine.resolve(RunFolder.STATS), "my own table\n");
        Files.writeString(mine.resolve(RunFolder.generationFileName(0)), "my notes\n");
        GeneticReanimation.Result result = evolve(mine.toString());
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).contains(mine + ": is not empty and holds no run");
        assertThat(mine.resolve(RunFolder.STATS)).hasContent("my own table");
        assertThat(mine.resolve(RunFolder.generationFileName(0))).hasContent("my notes");
        assertThat(mine.resolve(RunFolder.SETTINGS)).doesNotExist();
    }

    @Test
    void anEmptyPathIsRefused() {
        GeneticReanimation.Result result = evolve("");
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).contains("--out: the path is empty; name a folder");
    }

    @Test
    void aDanglingSymbolicLinkOrALoopIsNamedAsSuch() throws Exception {
        Path dangling = Files.createSymbolicLink(temp.resolve("dang"), temp.resolve("missing"));
        Path loop = temp.resolve("loop");
        Files.createSymbolicLink(loop, temp.resolve("loop2"));
        Files.createSymbolicLink(temp.resolve("loop2"), loop);
        for (Path link : new Path[] {dangling, loop}) {
            GeneticReanimation.Result result = evolve(link.toString());
            assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
            assertThat(result.err()).hasLineCount(1).contains(link + ": is a symbolic link that leads nowhere");
        }
    }

    @Test
    void aFolderLeftByARunKilledWhileItWasBeingCreatedIsTakenAgain() throws Exception {
        Path half = Files.createDirectories(temp.resolve("half"));
        Files.writeString(half.resolve(RunFolder.LOCK), "");
        Files.writeString(half.resolve(".run.properties.123-1.tmp"), "seed=");
        GeneticReanimation.Result result = evolve(half.toString());
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(half.resolve(".run.properties.123-1.tmp")).as("the interrupted creation's temporary file")
                .doesNotExist();
    }

    @Test
    void theStartOfARunStoppedBeforeItBeganIsRefusedNotTakenOver() throws Exception {
        Path stale = Files.createDirectories(temp.resolve("stale"));
        Files.writeString(stale.resolve(RunFolder.LOCK), "");
        Files.copy(SmallRuns.run(SmallRuns.config(1, 4, 20, 5), temp.resolve("donor")).resolve(
                RunFolder.generationFileName(0)), stale.resolve(RunFolder.INITIAL_POPULATION));
        byte[] population = Files.readAllBytes(stale.resolve(RunFolder.INITIAL_POPULATION));
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--out", stale.toString(), "--seed", "8",
                "--generations", "2", "--lifespan", "20", "--population", "4");
        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).contains(stale + ": holds " + RunFolder.INITIAL_POPULATION + " but no "
                + RunFolder.SETTINGS + ": a run from a population file was stopped before it began");
        assertThat(net.geneticreanimation.run.Soak.names(stale)).containsExactly(RunFolder.INITIAL_POPULATION,
                RunFolder.LOCK);
        assertThat(Files.readAllBytes(stale.resolve(RunFolder.INITIAL_POPULATION))).isEqualTo(population);

        // The experiment runner takes its runs' folders by the same rule.
        Path experiment = Files.writeString(temp.resolve("e.properties"), "seeds = 1-2\ngenerations = 2\n"
                + "population = 4\nlifespan = 20\n[only]\n");
        Path armRun = Files.createDirectories(temp.resolve("ex").resolve("only").resolve("seed-1"));
        Files.copy(stale.resolve(RunFolder.INITIAL_POPULATION), armRun.resolve(RunFolder.INITIAL_POPULATION));
        GeneticReanimation.Result experimented = GeneticReanimation.run("experiment", experiment.toString(), "--out",
                temp.resolve("ex").toString(), "--jobs", "1");
        assertThat(experimented.exitCode()).as(experimented.err()).isEqualTo(ExitCode.USAGE);
        assertThat(experimented.err()).hasLineCount(1).contains(armRun + ": holds " + RunFolder.INITIAL_POPULATION);
        assertThat(net.geneticreanimation.run.Soak.names(armRun)).containsExactly(RunFolder.INITIAL_POPULATION);
        assertThat(armRun.resolveSibling("seed-2")).as("refused before any run starts").doesNotExist();
    }

    @Test
    void aRefusedFolderIsLeftAsItWasWithoutALockFile() throws Exception {
        Path notes = Files.createDirectories(temp.resolve("n"));
        Files.writeString(notes.resolve("notes.txt"), "x\n");
        GeneticReanimation.Result result = evolve(notes.toString());
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(net.geneticreanimation.run.Soak.names(notes)).containsExactly("notes.txt");
    }

    @Test
    void aFolderSwappedForALinkToAnotherIsNeverWritten() throws Exception {
        Path user = Files.createDirectories(temp.resolve("user"));
        Files.writeString(user.resolve("mine.txt"), "mine\n");
        // Created, then the path is swapped for a link to the user's folder before the run writes
        // its first generation (rm -rf ro_a; ln -s user ro_a), the moment the hostile test caught.
        Path swapped = temp.resolve("ro_a");
        RunFolder folder = RunFolder.create(swapped, SmallRuns.config(2, 4, 20, 3), SmallRuns.VERSION);
        deleteTree(swapped);
        Files.createSymbolicLink(swapped, user);
        EvolutionRun run = new EvolutionRun(RunStart.fresh(SmallRuns.config(2, 4, 20, 3), folder), 1);
        assertThatThrownBy(() -> run.evolve(new EvolutionRun.Observer() {
        })).isInstanceOf(java.io.IOException.class).hasMessageContaining(swapped + ": is no longer the folder this run"
                + " began writing");
        assertThat(net.geneticreanimation.run.Soak.names(user)).containsExactly("mine.txt");

        // A run read for resuming and swapped before it continues: the same.
        Path cut = SmallRuns.run(SmallRuns.config(2, 4, 20, 3), temp.resolve("cut"));
        Files.writeString(cut.resolve(RunFolder.STATS), Files.readAllLines(cut.resolve(RunFolder.STATS)).get(0) + "\n");
        ResumePoint point = ResumePoint.read(cut);
        deleteTree(cut);
        Files.createSymbolicLink(cut, user);
        assertThatThrownBy(() -> new EvolutionRun(RunStart.saved(point), 1).evolve(new EvolutionRun.Observer() {
        })).hasMessageContaining(cut + ": is no longer the folder this run began writing");
        assertThat(net.geneticreanimation.run.Soak.names(user)).containsExactly("mine.txt");
    }

    private static void deleteTree(Path root) throws java.io.IOException {
        try (var paths = Files.walk(root)) {
            for (Path path : paths.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.delete(path);
            }
        }
    }

    @Test
    void anExperimentWithAnEmptyOutIsRefused() throws Exception {
        Path experiment = Files.writeString(temp.resolve("e.properties"), "seeds = 1\ngenerations = 1\n[only]\n");
        GeneticReanimation.Result result = GeneticReanimation.run("experiment", experiment.toString(), "--out", "");
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).contains("--out: the path is empty; name a folder");
        assertThat(Path.of("only")).doesNotExist();
    }

    @Test
    void resumeRemovesOnlyTheNamesTheRunWrites() throws Exception {
        Path folder = SmallRuns.run(SmallRuns.config(4, 4, 20, 3), temp.resolve("run"));
        Files.writeString(folder.resolve(RunFolder.STATS), String.join("\n",
                Files.readAllLines(folder.resolve(RunFolder.STATS)).subList(0, 3)) + "\n");
        String[] notMine = {"best-0030.txt", "generation-000000099.txt", "generation-99.txt", "best-3.txt.bak",
                ".notes.tmp", ".stats.csv.old.tmp"};
        for (String name : notMine) {
            Files.writeString(folder.resolve(name), "kept\n");
        }
        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--resume", folder.toString());
        assertThat(result.exitCode()).as(result.err()).isZero();
        for (String name : notMine) {
            assertThat(folder.resolve(name)).as(name).hasContent("kept");
        }
    }
}
