package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code replay --headless --all}: one CSV line per individual, then a summary of how they moved. */
class ReplayAllTest {
    @TempDir
    static Path dir;
    private static Path run;

    @BeforeAll
    static void evolveASmallRun() {
        run = SmallRuns.evolve("--seed", "2", "--population", "4", "--generations", "2", "--lifespan", "400")
                .into(dir.resolve("run"));
    }

    @Test
    void everyIndividualGetsALineWithItsRecordedAndRecomputedFitness() throws IOException {
        Path csv = dir.resolve("all.csv");
        Path population = run.resolve(RunFolder.generationFileName(1));

        Result result = run("replay", population.toString(), "--headless", "--all", "--check", "--csv", csv.toString());

        assertThat(result.exitCode()).as(result.out() + result.err()).isZero();
        List<String> lines = Files.readAllLines(csv);
        assertThat(lines).hasSize(5);
        assertThat(lines.get(0)).isEqualTo("file,index,recorded_fitness,fitness,failed,gait,turns,airborne_share,"
                + "highest_jump_px,airborne_share_after_step_300,highest_jump_after_step_300_px,"
                + "largest_bend_after_step_300,folded_share_after_step_300,work_px");
        for (int i = 1; i < lines.size(); i++) {
            String[] fields = lines.get(i).split(",");
            assertThat(fields).hasSize(14);
            assertThat(fields[0]).isEqualTo(population.toString());
            assertThat(fields[1]).isEqualTo(Integer.toString(i - 1));
            assertThat(fields[3]).as("recomputed equals recorded").isEqualTo(fields[2]);
            assertThat(fields[5]).isIn(net.geneticreanimation.sim.Gait.NAMES.toArray());
        }
        assertThat(result.out()).contains("4 worms, 0 failed").contains("fitness median")
                .contains("gaits rolling / hop-rolling / leaping / peristaltic / crawling / twitching / failed: ")
                .contains("every recomputed fitness matches the recorded one exactly");
    }

    @Test
    void severalFilesGoIntoOneTableAndTheCsvGoesToStandardOutputWithoutCsv() {
        Result result = run("replay", run.resolve("best-0.txt").toString(), run.resolve("best-1.txt").toString(),
                "--headless", "--all");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out().lines().toList()).hasSize(3).first().asString().startsWith("file,index,");
        assertThat(result.err()).contains("2 worms, 0 failed");
    }

    @Test
    void allNeedsHeadless() {
        Result result = run("replay", run.resolve("best-0.txt").toString(), "--all");

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).contains("--all needs --headless");
    }

    @Test
    void severalFilesNeedAll() {
        Result result = run("replay", run.resolve("best-0.txt").toString(), run.resolve("best-1.txt").toString(),
                "--headless");

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).contains("several files need --all");
    }

    @Test
    void aLeggedBodyGetsTheMeasuresOfWalkingAndHoppingAndTheirGaitsCounted() throws IOException {
        Path body = dir.resolve("stool.body");
        Files.writeString(body, String.join("\n",
                "part torso 40 10 -300 120",
                "part thigh-1 6 18 -315 144",
                "part shin-1 6 18 -315 172",
                "part thigh-2 6 18 -285 144",
                "part shin-2 6 18 -285 172",
                "joint hip-1 torso thigh-1 -315 130 drive servo limits -1.2 1.2",
                "joint knee-1 thigh-1 shin-1 -315 158 drive servo limits -1.5 0",
                "joint hip-2 torso thigh-2 -285 130 drive servo limits -1.2 1.2",
                "joint knee-2 thigh-2 shin-2 -285 158 drive servo limits -1.5 0",
                "track torso", ""));
        Path legged = SmallRuns.evolve("--seed", "2", "--population", "4", "--generations", "1", "--lifespan", "400",
                "--body", body.toString()).into(dir.resolve("legged"));

        Result result = run("replay", legged.resolve(RunFolder.generationFileName(0)).toString(), "--headless", "--all");

        assertThat(result.exitCode()).as(result.err()).isZero();
        List<String> lines = result.out().lines().toList();
        assertThat(lines.get(0)).endsWith(",folded_share_after_step_300,work_px,torso_up_share_after_step_300,stepping_feet,"
                + "feet,alternating_share_after_step_300,take_offs_after_step_300");
        assertThat(lines).hasSize(5);
        for (String line : lines.subList(1, lines.size())) {
            String[] fields = line.split(",");
            assertThat(fields).hasSize(19);
            assertThat(fields[16]).as("feet").isEqualTo("2");
        }
        assertThat(result.err()).contains("gaits rolling / hop-rolling / leaping / walking / hopping / peristaltic / crawling / "
                + "twitching / failed: ");
    }
}
