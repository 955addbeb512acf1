package net.geneticreanimation.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A short soak in the suite; the long one is the {@code soak} command (docs/reliability.md).
 * Heap flatness is left to the command: a few generations say nothing about it.
 */
class SoakTest {
    @TempDir
    Path temp;

    @Test
    void aRunInFivePiecesEqualsTheRunStraightThrough() throws Exception {
        Soak soak = new Soak(SmallRuns.config(40, 4, 20, 21), 5, 10, 2);
        List<Soak.HeapSample> heap = soak.runWhole(temp.resolve("whole"), SmallRuns.VERSION);
        List<Integer> ends = soak.runInPieces(temp.resolve("pieces"), SmallRuns.VERSION);
        assertThat(soak.stops()).containsExactly(8, 15, 24, 31);
        assertThat(ends).as("where each piece stopped").containsExactly(8, 15, 24, 31, 39);
        assertThat(Soak.differences(temp.resolve("whole"), temp.resolve("pieces"))).isEmpty();
        assertThat(Soak.names(temp.resolve("pieces"))).hasSize(2 * 40 + 3); // generation and best files, stats.csv, run.properties, run.lock
        assertThat(heap).extracting(Soak.HeapSample::generation).containsExactly(9, 19, 29, 39);
    }

    @Test
    void aDifferenceBetweenTheFoldersIsFound() throws Exception {
        Soak soak = new Soak(SmallRuns.config(4, 3, 10, 21), 2, 10, 1);
        soak.runWhole(temp.resolve("a"), SmallRuns.VERSION);
        soak.runInPieces(temp.resolve("b"), SmallRuns.VERSION);
        Files.writeString(temp.resolve("b").resolve("stats.csv"), "changed\n");
        Files.delete(temp.resolve("a").resolve("best-3.txt"));
        assertThat(Soak.differences(temp.resolve("a"), temp.resolve("b"))).containsExactly("stats.csv", "best-3.txt");
    }

    @Test
    void asManyPiecesAsGenerationsStopAfterEveryGeneration() throws Exception {
        assertThat(new Soak(SmallRuns.config(10, 3, 5, 1), 10, 10, 1).stops()).containsExactly(0, 1, 2, 3, 4, 5, 6, 7, 8);
        Soak soak = new Soak(SmallRuns.config(3, 3, 5, 1), 3, 10, 1);
        assertThat(soak.stops()).containsExactly(0, 1);
        soak.runWhole(temp.resolve("whole"), SmallRuns.VERSION);
        assertThat(soak.runInPieces(temp.resolve("pieces"), SmallRuns.VERSION)).containsExactly(0, 1, 2);
        assertThat(Soak.differences(temp.resolve("whole"), temp.resolve("pieces"))).isEmpty();
    }
}
