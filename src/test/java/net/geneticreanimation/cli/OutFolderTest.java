package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.RunFolder;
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
        assertThat(result.exitCode()).isEqualTo(Main.FAILURE);
        assertThat(result.err()).hasLineCount(1).contains(mine + ": is not empty and holds no run");
        assertThat(mine.resolve(RunFolder.STATS)).hasContent("my own table");
        assertThat(mine.resolve(RunFolder.generationFileName(0))).hasContent("my notes");
        assertThat(mine.resolve(RunFolder.SETTINGS)).doesNotExist();
    }

    @Test
    void anEmptyPathIsRefused() {
        GeneticReanimation.Result result = evolve("");
        assertThat(result.exitCode()).isEqualTo(Main.USAGE);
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
            assertThat(result.exitCode()).isEqualTo(Main.FAILURE);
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
