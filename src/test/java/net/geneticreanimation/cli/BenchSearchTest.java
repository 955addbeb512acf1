package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import net.geneticreanimation.testing.GeneticReanimation;
import org.junit.jupiter.api.Test;

/** {@code bench --search}: breeding's time against evaluating's, measured in one run of each algorithm. */
class BenchSearchTest {
    @Test
    void reportsBreedingOverEvaluatingForEachAlgorithm() {
        for (String algorithm : new String[] {"ga", "cma-es", "novelty", "map-elites"}) {
            GeneticReanimation.Result result = GeneticReanimation.run("bench", "--search", "--algorithm", algorithm,
                    "--search-generations", "4", "--lifespan", "60", "--threads", "1");
            assertThat(result.exitCode()).as(result.err()).isZero();
            assertThat(result.out()).contains("search.algorithm=" + algorithm + "\n")
                    .contains("search.generations_timed=3\n").contains("search.population=10\n");
            Matcher ratio = Pattern.compile("search\\.breed_over_evaluate=([0-9.]+)").matcher(result.out());
            assertThat(ratio.find()).isTrue();
            assertThat(Double.parseDouble(ratio.group(1))).isPositive().isLessThan(10);
        }
    }

    @Test
    void anUnknownAlgorithmIsRefusedInOneLine() {
        GeneticReanimation.Result result = GeneticReanimation.run("bench", "--search", "--algorithm", "pso");
        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().strip()).isEqualTo("--algorithm: algorithm must be one of ga, cma-es, novelty, map-elites, was 'pso'");
    }
}
