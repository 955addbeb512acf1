package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.search.NoveltyArchive;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code --algorithm novelty} and {@code --algorithm map-elites} through the command line: the
 * same bytes on 1 and 2 threads, an archive per generation, coverage and QD-score in a map's
 * stats.csv only, every individual replays exactly with its descriptors, a kill -9 and a resume
 * give the uninterrupted run's bytes, and bad values or a folder of another algorithm are refused.
 */
class BehaviourSearchRunTest {
    /** Lives past the settling steps, so that the descriptors measure something. */
    private static SmallRuns.Evolve run(String algorithm) {
        return SmallRuns.evolve("--seed", "1", "--population", "6", "--lifespan", "420", "--algorithm", algorithm,
                "--descriptors", "airborne,turns,height", "--map-resolution", "4", "--novelty-k", "3",
                "--mutation", "gaussian", "--mutation-rate", "0.3");
    }

    @TempDir
    Path temp;

    @Test
    void aMapElitesRunIsTheSameOnOneAndTwoThreadsKeepsItsMapAndReplaysExactly() throws Exception {
        SmallRuns.Evolve run = run("map-elites").and("--generations", "5");
        Path one = run.and("--threads", "1").into(temp.resolve("one"));
        Path two = run.and("--threads", "2").into(temp.resolve("two"));
        assertIdentical(one, two);
        List<StatsFile.Row> rows = StatsFile.read(one.resolve(RunFolder.STATS), 5);
        assertThat(Files.readString(one.resolve(RunFolder.STATS))).startsWith(StatsFile.MAP_HEADER + "\n");
        for (int g = 0; g < 5; g++) {
            EliteMap map = EliteMap.read(one.resolve(RunFolder.archiveFileName(g)));
            assertThat(map.descriptors()).containsExactly("airborne", "turns", "height");
            assertThat(map.cells()).isEqualTo(64);
            assertThat(map.elites()).isNotEmpty();
            assertThat(rows.get(g).coverage()).isEqualTo(map.coverage());
            assertThat(rows.get(g).qdScore()).isEqualTo(map.qdScore());
            if (g > 0) {
                assertThat(map.coverage()).isGreaterThanOrEqualTo(rows.get(g - 1).coverage());
            }
            assertReplaysExactlyWithDescriptors(one, g);
        }
        // Each elite is a life of the run, with the fitness and descriptors it was recorded with.
        EliteMap last = EliteMap.read(one.resolve(RunFolder.archiveFileName(4)));
        String generations = "";
        for (int g = 0; g < 5; g++) {
            generations += Files.readString(one.resolve(RunFolder.generationFileName(g)));
        }
        for (EliteMap.Elite elite : last.elites()) {
            assertThat(generations).contains(elite.fitness() + " ");
        }
        assertThat(one.resolve(RunFolder.archiveFileName(5))).doesNotExist();
    }

    @Test
    void aNoveltyRunIsTheSameOnOneAndTwoThreadsKeepsItsArchiveAndReplaysExactly() throws Exception {
        SmallRuns.Evolve run = run("novelty").and("--generations", "5");
        Path one = run.and("--threads", "1").into(temp.resolve("one"));
        Path two = run.and("--threads", "2").into(temp.resolve("two"));
        assertIdentical(one, two);
        assertThat(Files.readString(one.resolve(RunFolder.STATS))).startsWith(StatsFile.HEADER + "\n");
        int members = 0;
        for (int g = 0; g < 5; g++) {
            NoveltyArchive archive = NoveltyArchive.read(one.resolve(RunFolder.archiveFileName(g)));
            assertThat(archive.novelty()).hasSize(6);
            assertThat(java.util.Arrays.stream(archive.novelty()).min().orElseThrow()).isNotNegative();
            assertThat(archive.members().size()).isGreaterThanOrEqualTo(members);
            members = archive.members().size();
            assertReplaysExactlyWithDescriptors(one, g);
        }
        assertThat(members).isPositive();
    }

    private static void assertReplaysExactlyWithDescriptors(Path folder, int g) {
        GeneticReanimation.Result replay = GeneticReanimation.run("replay",
                folder.resolve(RunFolder.generationFileName(g)).toString(), "--headless", "--all", "--check");
        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.err()).contains("every recomputed fitness matches the recorded one exactly");
        assertThat(replay.out()).contains(",descriptor_airborne,descriptor_turns,descriptor_height\n");
    }

    @Test
    void aMapElitesRunKilledAfterGenerationTwoAndResumedEqualsTheUninterruptedOne() throws Exception {
        run("map-elites").assertKilledAndResumedIsUninterrupted(8, 2, temp);
    }

    @Test
    void aNoveltyRunKilledAfterGenerationTwoAndResumedEqualsTheUninterruptedOne() throws Exception {
        run("novelty").assertKilledAndResumedIsUninterrupted(8, 2, temp);
    }

    @Test
    void aFolderOfOneAlgorithmResumedAsAnotherIsRefused() throws Exception {
        for (String[] swap : new String[][] {{"ga", "novelty"}, {"novelty", "map-elites"}, {"map-elites", "ga"},
                {"map-elites", "novelty"}, {"cma-es", "map-elites"}}) {
            Path folder = run(swap[0]).and("--generations", "3", "--lifespan", "60")
                    .into(temp.resolve("made-" + swap[0] + "-" + swap[1]));
            Path settings = folder.resolve(RunFolder.SETTINGS);
            Files.writeString(settings, Files.readString(settings).replace("\nalgorithm=" + swap[0] + "\n",
                    "\nalgorithm=" + swap[1] + "\n").replace("\ngenerations=3\n", "\ngenerations=5\n"));
            GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", folder.toString());
            assertThat(resumed.exitCode()).as(String.join(" as ", swap) + ": " + resumed.out() + resumed.err())
                    .isEqualTo(2);
            assertThat(resumed.err().strip()).doesNotContain("\n").contains(folder.toString());
            assertThat(folder.resolve(RunFolder.generationFileName(3))).doesNotExist();
        }
    }

    @Test
    void badValuesAreRefusedInOneLine() {
        Path out = temp.resolve("refused");
        GeneticReanimation.assertRefusedInOneLine("--algorithm: algorithm must be one of ga, cma-es, novelty, "
                + "map-elites, was 'qd'", out, "evolve", "--algorithm", "qd", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--descriptors: descriptors must list names from airborne, turns, "
                + "height, swing, jump, duty-1, duty-2, duty-3, duty-4, duty-5, duty-6, duty-7, duty-8, separated by "
                + "commas; 'speed' is none of them", out, "evolve", "--algorithm", "novelty", "--descriptors",
                "airborne,speed", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--map-resolution: map-resolution must be in 1..1000, was 0", out,
                "evolve", "--algorithm", "map-elites", "--map-resolution", "0", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--novelty-k: novelty-k must be in 1..10000, was 0", out,
                "evolve", "--algorithm", "novelty", "--novelty-k", "0", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--mutation-sigma: mutation-sigma must be in (0, 2.0], was 0.0", out,
                "evolve", "--algorithm", "map-elites", "--mutation", "gaussian", "--mutation-sigma", "0",
                "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--descriptors: algorithm=map-elites needs a grid over two or more "
                + "descriptors; descriptors names 1", out, "evolve", "--algorithm", "map-elites", "--descriptors",
                "turns", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--descriptors: descriptor duty-1 needs a body with 1 feet; body "
                + "worm has 0", out, "evolve", "--algorithm", "map-elites", "--descriptors", "turns,duty-1",
                "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--map-resolution: map-resolution 1000 over 3 "
                + "descriptors is a grid of more than 1000000 cells", out, "evolve", "--algorithm", "map-elites",
                "--descriptors", "turns,airborne,height", "--map-resolution", "1000", "--out", out.toString());
    }
}
