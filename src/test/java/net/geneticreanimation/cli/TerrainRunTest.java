package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Runs on a terrain and in water through the real command line: the same folder on 1 and 2
 * threads, every best replaying exactly, a run that keeps its terrain after the terrain file
 * goes, and a genome re-evaluated on another terrain.
 */
class TerrainRunTest {
    private static final SmallRuns.Evolve SMALL = SmallRuns.evolve("--seed", "1", "--generations", "3",
            "--population", "6", "--lifespan", "900");

    @TempDir
    Path temp;

    private void assertSameOnOneAndTwoThreadsAndReplaysExactly(String... options) {
        Path one = SMALL.and(options).and("--threads", "1").into(temp.resolve("one"));
        Path two = SMALL.and(options).and("--threads", "2").into(temp.resolve("two"));

        assertIdentical(one, two);
        for (int g = 0; g < 3; g++) {
            GeneticReanimation.Result replay = GeneticReanimation.run("replay", one.resolve("best-" + g + ".txt")
                    .toString(), "--headless", "--check");
            assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
            assertThat(replay.out()).contains("exact match");
        }
    }

    @Test
    void aRunOnHillsIsTheSameOnOneAndTwoThreadsAndReplaysExactly() {
        assertSameOnOneAndTwoThreadsAndReplaysExactly("--terrain", "hills");
    }

    @Test
    void aRunInWaterIsTheSameOnOneAndTwoThreadsAndReplaysExactly() {
        assertSameOnOneAndTwoThreadsAndReplaysExactly("--medium", "water");
    }

    @Test
    void aRunOnHillsDrawnAnewEachGenerationReplaysEachGenerationOnItsOwnHills() throws Exception {
        assertSameOnOneAndTwoThreadsAndReplaysExactly("--terrain", "hills", "--terrain-varies", "generation");
        GeneticReanimation.Result all = GeneticReanimation.run("replay", temp.resolve("one/generation-2.txt").toString(),
                "--headless", "--all", "--check");
        assertThat(all.exitCode()).as(all.err()).isZero();
        assertThat(all.err()).contains("generation 2's terrain").contains("every recomputed fitness matches");
    }

    @Test
    void aRunKeepsItsTerrainAfterTheFileGoes() throws Exception {
        Path terrain = Files.writeString(temp.resolve("ramp.terrain"), "seed 3\npoint -220 190\npoint 200 150\n"
                + "rough height 3 from 200 to 2000\n");
        Path run = SMALL.and("--terrain", terrain.toString()).into(temp.resolve("run"));
        Files.delete(terrain);

        assertThat(Files.readString(run.resolve("run.properties")))
                .contains("\nterrain=ramp: seed 3; point -220 190; point 200 150; rough height 3 spacing 10 from 200 to"
                        + " 2000\n");
        GeneticReanimation.Result replay = GeneticReanimation.run("replay", run.resolve("best-2.txt").toString(),
                "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void aGenomeReEvaluatedOnAnotherTerrainMovesOtherwise() throws Exception {
        // A steep ramp right where the worm's nose starts, so that even a worm that hardly moves meets it.
        Path ramp = Files.writeString(temp.resolve("ramp.terrain"), "point -220 190\npoint 0 130\n");
        Path run = SMALL.and("--terrain", ramp.toString()).into(temp.resolve("run"));
        String best = run.resolve("best-2.txt").toString();

        GeneticReanimation.Result same = GeneticReanimation.run("replay", best, "--headless", "--check", "--terrain",
                ramp.toString());
        GeneticReanimation.Result flat = GeneticReanimation.run("replay", best, "--headless", "--terrain", "flat");

        assertThat(same.exitCode()).as(same.err()).isZero();
        assertThat(same.out()).contains("on terrain ramp").contains("exact match");
        assertThat(flat.exitCode()).as(flat.err()).isZero();
        assertThat(recomputed(flat.out())).isNotEqualTo(recomputed(same.out()));
    }

    @Test
    void aTraceOnATerrainGivesTheGroundUnderEachPart() throws Exception {
        Path run = SMALL.and("--terrain", "stairs-down").into(temp.resolve("run"));
        Path trace = temp.resolve("trace.csv");

        GeneticReanimation.Result result = GeneticReanimation.run("replay", run.resolve("best-2.txt").toString(),
                "--headless", "--trace", trace.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines.get(0)).endsWith(",gap3,ground0,ground1,ground2,ground3,ground4,work_px");
        String[] first = lines.get(1).split(",");
        assertThat(Double.parseDouble(first[first.length - 2])).isEqualTo(190.0);
    }

    private static String recomputed(String out) {
        return out.lines().filter(line -> line.contains("recomputed fitness")).findFirst().orElseThrow();
    }
}
