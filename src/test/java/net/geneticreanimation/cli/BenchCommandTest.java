package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.TestBodies;
import org.junit.jupiter.api.Test;

/**
 * The bench command's output and checks, not its figures: speed and allocation targets are
 * measured by {@code bench} itself (docs/performance.md), never asserted here, where a loaded
 * machine would make them fail at random. Short runs keep the test quick.
 */
class BenchCommandTest {
    private static GeneticReanimation.Result bench(String... args) {
        return GeneticReanimation.run(GeneticReanimation.args("bench", args));
    }

    private static Map<String, String> keyValues(GeneticReanimation.Result result) {
        Map<String, String> values = new HashMap<>();
        for (String line : result.out().split("\n")) {
            int eq = line.indexOf('=');
            if (eq > 0 && line.substring(0, eq).matches("[a-z0-9_.-]+")) {
                values.put(line.substring(0, eq), line.substring(eq + 1).trim());
            }
        }
        return values;
    }

    @Test
    void printsTheRatiosAsKeyValueLinesAndFindsResultsIdenticalOnAllThreads() {
        GeneticReanimation.Result result = bench("--lifespan", "120", "--repetitions", "2", "--genomes", "4", "--threads", "2",
                "--scaling-lifespan", "10");
        assertThat(result.exitCode()).as(result.err()).isZero();
        Map<String, String> kv = keyValues(result);
        assertThat(kv).containsKeys("floor_steps_per_s", "evals_per_s_1", "evals_per_s_all", "threads", "overhead",
                "efficiency", "speedup", "generation_ms", "generation_ms_1", "generation_efficiency", "generation_ms_pop_10", "generation_ms_pop_100",
                "generation_ms_pop_1000", "alloc_bytes_per_eval", "alloc_bytes_per_world", "gc_count", "gc_full_count");
        assertThat(kv.get("threads")).isEqualTo("2");
        assertThat(kv.get("identical")).isEqualTo("true");
        assertThat(Double.parseDouble(kv.get("floor_steps_per_s"))).isPositive();
        assertThat(Double.parseDouble(kv.get("efficiency"))).isPositive();
        assertThat(result.out()).contains("physics floor, open-loop", "parallel efficiency", "result: overhead");
    }

    @Test
    void measuresTheMuscleWormWithItsOwnGenomesAndFindsOneAndAllThreadsIdentical() {
        GeneticReanimation.Result result = bench("--joint", "muscle", "--lifespan", "120", "--repetitions", "1", "--genomes", "2",
                "--threads", "2", "--no-scaling");

        assertThat(result.exitCode()).as(result.err()).isZero();
        Map<String, String> kv = keyValues(result);
        assertThat(kv.get("identical")).isEqualTo("true");
        assertThat(Double.parseDouble(kv.get("floor_steps_per_s"))).isPositive();
        assertThat(Double.parseDouble(kv.get("evals_per_s_all"))).isPositive();
    }

    @Test
    void measuresTheBodyGivenAgainstItsOwnFloor() {
        String quadruped = TestBodies.path("test-quadruped").toString();
        GeneticReanimation.Result result = bench("--body", quadruped, "--lifespan", "80", "--repetitions", "1",
                "--genomes", "2", "--threads", "2", "--no-scaling");

        assertThat(result.exitCode()).as(result.err()).isZero();
        Map<String, String> kv = keyValues(result);
        assertThat(kv).containsEntry("body", "test-quadruped").containsEntry("parts", "9").containsEntry("joints", "8")
                .containsEntry("identical", "true");
        assertThat(Double.parseDouble(kv.get("contacts_per_step"))).as("its feet stand on the ground").isPositive();
        assertThat(Double.parseDouble(kv.get("floor_steps_per_s"))).isPositive();
        assertThat(result.out()).contains("body: test-quadruped, 9 parts, 8 joints");
        assertThat(result.err()).contains("generations of 10 animals");
    }

    @Test
    void measuresAShippedBodyByName() {
        GeneticReanimation.Result result = bench("--body", "snake-12", "--lifespan", "40", "--repetitions", "1",
                "--warmups", "0", "--genomes", "1", "--threads", "1", "--no-scaling");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(keyValues(result)).containsEntry("body", "snake-12").containsEntry("parts", "12");
    }

    @Test
    void comparesSeveralBodiesSideBySide() {
        String starfish = TestBodies.path("test-starfish").toString();
        GeneticReanimation.Result result = bench("--body", "worm", "--body", starfish, "--lifespan", "60",
                "--repetitions", "1", "--warmups", "0", "--genomes", "2", "--threads", "2");

        assertThat(result.exitCode()).as(result.err()).isZero();
        Map<String, String> kv = keyValues(result);
        assertThat(kv).containsEntry("body.worm.parts", "5").containsEntry("body.worm.joints", "4")
                .containsEntry("body.test-starfish.parts", "6").containsEntry("body.test-starfish.joints", "5")
                .containsEntry("body.worm.identical", "true").containsEntry("body.test-starfish.identical", "true")
                .containsKeys("body.worm.floor_steps_per_s", "body.test-starfish.overhead",
                        "body.test-starfish.contacts_per_step", "body.worm.evals_per_s_1");
        assertThat(result.out().lines().filter(line -> line.startsWith("worm ") || line.startsWith("test-starfish "))
                .count()).as(result.out()).isEqualTo(2);
    }

    @Test
    void refusesABodyItCannotReadWithOneLine() throws Exception {
        java.nio.file.Path bad = java.nio.file.Files.createTempFile("bad", ".body");
        try {
            java.nio.file.Files.writeString(bad, "part a 20 10 0 100\npart b 20 10 0 100\njoint j a b 0 100\ntrack a\n");
            GeneticReanimation.Result result = bench("--body", bad.toString(), "--lifespan", "10");

            assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
            assertThat(result.err().strip()).doesNotContain("\n").startsWith(bad + ":2: ").contains("overlaps");
            assertThat(result.out()).isEmpty();
        } finally {
            java.nio.file.Files.delete(bad);
        }
    }

    @Test
    void reportsTheAllocationOfAnEvaluationAndOfItsWorld() {
        GeneticReanimation.Result result = bench("--lifespan", "100", "--repetitions", "1", "--genomes", "2",
                "--threads", "1", "--no-scaling");
        assertThat(result.exitCode()).as(result.err()).isZero();
        Map<String, String> kv = keyValues(result);
        assertThat(Double.parseDouble(kv.get("alloc_bytes_per_eval"))).isPositive();
        assertThat(Double.parseDouble(kv.get("alloc_bytes_per_world"))).isPositive();
        assertThat(Double.parseDouble(kv.get("alloc_bytes_per_step"))).isNotNegative();
        assertThat(Double.parseDouble(kv.get("alloc_bytes_per_step_floor"))).isNotNegative();
    }

    @Test
    void comparesTheSolverSettingsWhenAsked() {
        GeneticReanimation.Result result = bench("--lifespan", "60", "--repetitions", "1", "--warmups", "0",
                "--genomes", "3", "--no-scaling", "--compare-solver");
        assertThat(result.exitCode()).as(result.err()).isZero();
        Map<String, String> kv = keyValues(result);
        assertThat(kv).containsKeys("solver_configured_20_10_speed", "solver_iterations_8_3_speed",
                "solver_continuous_collision_on_rank_correlation", "solver_sleeping_on_mean_abs_change_px");
        assertThat(kv.get("solver_configured_20_10_mean_abs_change_px")).isEqualTo("0.0000");
    }

    @Test
    void refusesABadOptionWithOneLineAndExitCode2() {
        GeneticReanimation.Result result = bench("--repetitions", "0");

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).doesNotContain("\n").contains("--repetitions must be in 1..1000");
        assertThat(result.out()).isEmpty();
    }

    @Test
    void theExperimentMeasureTimesTheSameRunsOneAtATimeAndAtOnce() {
        GeneticReanimation.Result result = bench("--experiment", "--experiment-runs", "2", "--experiment-generations", "2", "--lifespan", "30",
                "--repetitions", "1", "--warmups", "0", "--threads", "2");
        assertThat(result.exitCode()).as(result.err()).isZero();
        Map<String, String> kv = keyValues(result);
        assertThat(kv).containsEntry("experiment.runs", "2").containsEntry("experiment.jobs", "2")
                .containsKeys("experiment.one_at_a_time_seconds", "experiment.at_once_seconds", "experiment.cpu_efficiency");
        assertThat(Double.parseDouble(kv.get("experiment.speed_up"))).isPositive();
        assertThat(Double.parseDouble(kv.get("experiment.efficiency")))
                .isEqualTo(Double.parseDouble(kv.get("experiment.speed_up")) / 2, org.assertj.core.api.Assertions.within(0.001));
    }

    // Moved here from BenchSearchTest: bench --search: breeding's time against evaluating's, measured in one run of each algorithm.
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
