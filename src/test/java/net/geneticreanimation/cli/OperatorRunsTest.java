package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The GA's operator settings through the command line: each non-default operator on 1 and 2
 * threads gives the same bytes, is recorded in run.properties, replays exactly, survives a kill
 * and a resume, and bad values are refused in one line.
 */
class OperatorRunsTest {
    private static final int GENERATIONS = 5;
    private static final SmallRuns.Evolve RUN = SmallRuns.evolve("--seed", "1", "--population", "6", "--lifespan", "120",
            "--generations", Integer.toString(GENERATIONS), "--mutation-rate", "0.2");

    @TempDir
    Path temp;

    @ParameterizedTest
    @ValueSource(strings = {"--selection rank --crossover two-point", "--selection roulette --crossover uniform",
            "--selection uniform --mutation gaussian --mutation-sigma 0.3"})
    void aRunWithOtherOperatorsIsTheSameOnOneAndTwoThreadsAndReplaysExactly(String options) throws Exception {
        SmallRuns.Evolve run = RUN.and(options.split(" "));
        Path one = run.and("--threads", "1").into(temp.resolve("one"));
        Path two = run.and("--threads", "2").into(temp.resolve("two"));
        assertIdentical(one, two);
        String settings = Files.readString(one.resolve(RunFolder.SETTINGS));
        String[] words = options.split(" ");
        for (int i = 0; i < words.length; i += 2) {
            assertThat(settings).contains("\n" + words[i].substring(2) + "=" + words[i + 1] + "\n");
        }
        for (int g = 0; g < GENERATIONS; g++) {
            GeneticReanimation.Result replay = GeneticReanimation.run("replay",
                    one.resolve(RunFolder.generationFileName(g)).toString(), "--headless", "--all", "--check");
            assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
            assertThat(replay.out() + replay.err()).contains("every recomputed fitness matches the recorded one exactly");
        }
    }

    @Test
    void aRunOfOtherOperatorsKilledAfterGenerationTwoAndResumedEqualsTheUninterruptedOne() throws Exception {
        RUN.and("--selection", "rank", "--crossover", "uniform", "--mutation", "gaussian")
                .assertKilledAndResumedIsUninterrupted(12, 2, temp);
    }

    @Test
    void anUnknownOperatorOrASigmaOfZeroIsRefusedInOneLine() {
        Path out = temp.resolve("refused");
        GeneticReanimation.assertRefusedInOneLine("--selection: selection must be one of tournament, rank, roulette, "
                + "uniform, was 'best'", out, "evolve", "--selection", "best", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--crossover: crossover must be one of one-point, two-point, "
                + "uniform, was 'three-point'", out, "evolve", "--crossover", "three-point", "--out", out.toString());
        GeneticReanimation.assertRefusedInOneLine("--mutation-sigma: mutation-sigma must be in (0, 2.0], was 0.0", out,
                "evolve", "--mutation", "gaussian", "--mutation-sigma", "0", "--out", out.toString());
    }
}
