package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CompareOriginalCommandTest {
    private static final Path ORIGINAL = Path.of("reference", "original-evolution");
    @TempDir
    static Path dir;
    private static Path first;
    private static Path second;

    @BeforeAll
    static void evolveTwoShortRuns() {
        SmallRuns.Evolve small = SmallRuns.evolve("--generations", "3", "--population", "4", "--lifespan", "200");
        first = small.and("--seed", "1").into(dir.resolve("seed-1"));
        second = small.and("--seed", "2").into(dir.resolve("seed-2"));
    }

    @Test
    void printsTheMedianOfEachSideAndTheTestPerGeneration() {
        Result result = run("compare-original", first.toString(), second.toString(), "--generations", "0,2");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains("2 runs here against 24 seeds of the 2009 program")
                .contains("| best of generation | here: median (IQR), px | 2009 program: median (IQR), px")
                .containsPattern("\\n\\| 0 \\| -?\\d+ \\(-?\\d+ to -?\\d+\\) \\| -?\\d+ \\(-?\\d+ to -?\\d+\\) \\| [01]\\.\\d{3} \\| [01]\\.\\d{2} \\|\\n")
                .containsPattern("\\n\\| 2 \\| ")
                .containsPattern("final bests \\(generation 2\\) rolling here: [012] of 2");
    }

    @Test
    void aGenerationARunDoesNotHoldIsRefusedInOneLine() {
        Result result = run("compare-original", first.toString(), "--generations", "0,5");

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).isEqualTo(first.resolve("stats.csv")
                + ": holds 3 generations; generation 5 is not among them");
    }

    @Test
    void aMalformedLineOfTheOriginalsStatisticsIsNamedByFileAndLine() throws IOException {
        Path original = dir.resolve("original");
        Path seed = Files.createDirectories(original.resolve("seed-1"));
        Files.writeString(seed.resolve("stats.csv"), "generation,min,mean,max,nan\n0,1,2,3,0\n1,1,2,many,0\n2,1,2,3,0\n");

        Result result = run("compare-original", first.toString(), "--original", original.toString(), "--generations", "0,2");

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).isEqualTo(seed.resolve("stats.csv") + ":3: max must be a number, was 'many'");
    }

    @Test
    void aFolderThatIsNotARunIsRefusedInOneLine() {
        Result result = run("compare-original", dir.resolve("missing").toString());

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).isEqualTo(dir.resolve("missing") + ": no such run folder");
    }
}
