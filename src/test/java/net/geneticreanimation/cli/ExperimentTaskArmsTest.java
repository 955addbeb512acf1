package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.testing.GeneticReanimation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Experiment arms that differ by task: each arm's runs are of its own task (their files say so),
 * the report names each arm's task and unit, and only arms of the first arm's task are compared
 * with it.
 */
class ExperimentTaskArmsTest {
    @TempDir
    Path temp;

    @Test
    void anArmOfTaskJumpRunsJumpsAndTheReportNamesEachArmsUnit() throws Exception {
        Path file = Files.writeString(temp.resolve("tasks.properties"), """
                seeds = 1-2
                generations = 2
                lifespan = 150
                population = 4

                [distance]

                [heavy]
                gravity = 100

                [jump]
                task = jump
                """);
        Path out = temp.resolve("out");
        GeneticReanimation.Result run = GeneticReanimation.run("experiment", file.toString(), "--out", out.toString(),
                "--jobs", "1");
        assertThat(run.exitCode()).as(run.err()).isZero();
        Path jump = out.resolve("jump").resolve("seed-1");
        assertThat(Files.readString(jump.resolve("run.properties"))).contains("\ntask=jump\n");
        assertThat(Files.readAllLines(jump.resolve("stats.csv")).get(0)).isEqualTo("# task jump, fitness in px");
        assertThat(Files.readAllLines(out.resolve("distance").resolve("seed-1").resolve("stats.csv")).get(0))
                .isEqualTo("generation,min,mean,max,failed");
        GeneticReanimation.Result replay = GeneticReanimation.run("replay", jump.resolve("best-1.txt").toString(),
                "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        assertThat(replay.out()).contains("task: jump (px)").contains("exact match");

        GeneticReanimation.Result report = GeneticReanimation.run("experiment", file.toString(), "--out",
                out.toString(), "--report");
        assertThat(report.exitCode()).as(report.err()).isZero();
        String md = Files.readString(out.resolve("report.md"));
        assertThat(md).contains("| arm | settings changed | task (fitness unit) | runs finished |")
                .contains("| distance | (base settings) | distance (px) | 2 of 2 |")
                .contains("| jump | task=jump | jump (px) | 2 of 2 |")
                .contains("in each arm's task's unit")
                .contains("Only the arms of the first arm's task (distance) are compared with it");
        List<String> comparison = md.lines().filter(line -> line.startsWith("| jump | ")).toList();
        assertThat(comparison).anySatisfy(line -> assertThat(line).contains("| n/a |"));
        assertThat(md.lines().filter(line -> line.startsWith("| heavy | ") && line.contains("| n/a |"))).isEmpty();
    }

    @Test
    void armsOfOneTaskKeepTheReportAsItWas() throws Exception {
        Path file = Files.writeString(temp.resolve("one.properties"), """
                seeds = 1
                generations = 1
                lifespan = 100
                population = 4

                [a]

                [b]
                gravity = 100
                """);
        Path out = temp.resolve("one");
        assertThat(GeneticReanimation.run("experiment", file.toString(), "--out", out.toString(), "--jobs", "1")
                .exitCode()).isZero();
        assertThat(GeneticReanimation.run("experiment", file.toString(), "--out", out.toString(), "--report")
                .exitCode()).isZero();
        String md = Files.readString(out.resolve("report.md"));
        assertThat(md).contains("| arm | settings changed | runs finished |")
                .contains("The best fitness of the last generation of each run, px (percentiles")
                .doesNotContain("task (fitness unit)");
    }
}
