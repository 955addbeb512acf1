package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.search.CmaState;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code --algorithm cma-es} through the command line: the same bytes on 1 and 2 threads, a state
 * file per generation, every individual replays exactly, a kill -9 and a resume give the
 * uninterrupted run's bytes, and bad values or a folder of another algorithm are refused.
 */
class CmaEsRunTest {
    private static final SmallRuns.Evolve RUN = SmallRuns.evolve("--seed", "1", "--population", "6", "--lifespan", "120",
            "--algorithm", "cma-es");

    @TempDir
    Path temp;

    @Test
    void aCmaEsRunIsTheSameOnOneAndTwoThreadsKeepsItsStateAndReplaysExactly() throws Exception {
        SmallRuns.Evolve run = RUN.and("--generations", "5");
        Path one = run.and("--threads", "1").into(temp.resolve("one"));
        Path two = run.and("--threads", "2").into(temp.resolve("two"));
        assertIdentical(one, two);
        assertThat(Files.readString(one.resolve(RunFolder.SETTINGS))).contains("\nalgorithm=cma-es\n");
        for (int g = 0; g < 5; g++) {
            CmaState state = CmaState.parse(Files.readString(one.resolve(RunFolder.searchStateFileName(g))));
            assertThat(state.generation()).isEqualTo(g);
            GeneticReanimation.Result replay = GeneticReanimation.run("replay",
                    one.resolve(RunFolder.generationFileName(g)).toString(), "--headless", "--all", "--check");
            assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
            assertThat(replay.out() + replay.err()).contains("every recomputed fitness matches the recorded one exactly");
        }
        assertThat(one.resolve(RunFolder.searchStateFileName(5))).doesNotExist();
        Path ga = SmallRuns.evolve("--seed", "1", "--population", "6", "--lifespan", "120", "--generations", "5")
                .into(temp.resolve("ga"));
        assertThat(Files.readString(one.resolve(RunFolder.generationFileName(1))))
                .isNotEqualTo(Files.readString(ga.resolve(RunFolder.generationFileName(1))));
        assertThat(ga.resolve(RunFolder.searchStateFileName(0))).doesNotExist();
    }

    @Test
    void aCmaEsRunKilledAfterGenerationTwoAndResumedEqualsTheUninterruptedOne() throws Exception {
        RUN.assertKilledAndResumedIsUninterrupted(12, 2, temp);
    }

    @Test
    void aFolderOfOneAlgorithmResumedAsAnotherIsRefused() throws Exception {
        for (String[] swap : new String[][] {{"ga", "cma-es"}, {"cma-es", "ga"}}) {
            Path folder = SmallRuns.evolve("--seed", "2", "--population", "6", "--lifespan", "120", "--generations", "4",
                    "--algorithm", swap[0]).into(temp.resolve("made-" + swap[0]));
            Path settings = folder.resolve(RunFolder.SETTINGS);
            Files.writeString(settings, Files.readString(settings).replace("\nalgorithm=" + swap[0] + "\n",
                    "\nalgorithm=" + swap[1] + "\n").replace("\ngenerations=4\n", "\ngenerations=6\n"));
            GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", folder.toString());
            assertThat(resumed.exitCode()).as(resumed.out() + resumed.err()).isEqualTo(2);
            assertThat(resumed.err().strip()).doesNotContain("\n").contains(folder.toString());
            assertThat(folder.resolve(RunFolder.generationFileName(4))).doesNotExist();
        }
    }

    @Test
    void anUnknownAlgorithmOrACmaEsSigmaOfZeroIsRefusedInOneLine() {
        Path out = temp.resolve("refused");
        GeneticReanimation.assertRefusedInOneLine("--algorithm: algorithm must be one of ga, cma-es, novelty, map-elites, was 'pso'", out,
                "evolve", "--algorithm", "pso", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--cma-es-sigma: cma-es-sigma must be in (0, 2.0], was 0.0", out,
                "evolve", "--algorithm", "cma-es", "--cma-es-sigma", "0", "--out", out.toString());
    }
}
