package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A run's files say the task and unit of their fitness (a distance run's none, so its bytes are
 * the original's format), and resume and replay refuse a file whose task is not its settings'.
 */
class TaskFilesTest {
    private static final SmallRuns.Evolve SMALL = SmallRuns.evolve("--seed", "1", "--generations", "2",
            "--population", "4", "--lifespan", "150");

    @TempDir
    Path temp;

    @Test
    void aJumpRunsFilesSayTheirTaskAndADistanceRunsDoNot() throws Exception {
        Path jump = SMALL.and("--task", "jump").into(temp.resolve("jump"));
        assertThat(Files.readAllLines(jump.resolve("stats.csv")).subList(0, 2))
                .containsExactly("# task jump, fitness in px", "generation,min,mean,max,failed");
        for (String file : List.of("best-1.txt", "generation-1.txt")) {
            assertThat(Files.readAllLines(jump.resolve(file)).get(3)).as(file).isEqualTo("#   task jump, fitness in px");
        }
        Path energy = SMALL.and("--task", "distance-per-energy").into(temp.resolve("energy"));
        assertThat(Files.readAllLines(energy.resolve("best-0.txt")).get(3))
                .isEqualTo("#   task distance-per-energy, fitness in px per 1000 kg px^2/s^2");
        Path distance = SMALL.into(temp.resolve("distance"));
        assertThat(Files.readString(distance.resolve("stats.csv"))).doesNotContain("task");
        assertThat(Files.readString(distance.resolve("best-1.txt"))).doesNotContain("task");
    }

    @Test
    void resumeAndReplayRefuseAFileOfAnotherTaskThanTheSettingsInOneLine() throws Exception {
        Path run = SMALL.and("--task", "jump").into(temp.resolve("run"));
        Path settings = run.resolve("run.properties");
        Files.writeString(settings, Files.readString(settings).replace("\ntask=jump\n", "\ntask=distance\n"));

        GeneticReanimation.Result resume = GeneticReanimation.run("evolve", "--resume", run.toString());
        assertThat(resume.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(resume.err().strip()).isEqualTo(run.resolve("stats.csv") + ":1: holds fitness of task jump (px),"
                + " but the run's settings (run.properties) are of task distance (px)");

        GeneticReanimation.Result replay = GeneticReanimation.run("replay", run.resolve("best-1.txt").toString(),
                "--headless", "--check");
        assertThat(replay.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(replay.err()).startsWith(run.resolve("best-1.txt") + ":4: holds fitness of task jump (px), but the"
                + " settings read with it").hasLineCount(1);
    }

    @Test
    void aRunMadeBeforeTaskLinesReadsAsItsSettingsTask() throws Exception {
        Path run = SMALL.and("--task", "jump").into(temp.resolve("before"));
        try (var files = Files.list(run)) {
            for (Path file : files.filter(f -> f.toString().endsWith(".txt") || f.toString().endsWith(".csv")).toList()) {
                List<String> lines = Files.readAllLines(file);
                Files.write(file, lines.stream().filter(l -> !l.matches("#\\s+task jump, fitness in px")).toList());
            }
        }
        assertThat(Files.readString(run.resolve("stats.csv"))).doesNotContain("task");

        GeneticReanimation.Result replay = GeneticReanimation.run("replay", run.resolve("best-1.txt").toString(),
                "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        assertThat(replay.out()).contains("task: jump (px)").contains("exact match");
        Files.delete(run.resolve("best-1.txt"));
        Files.delete(run.resolve("generation-1.txt"));
        List<String> stats = Files.readAllLines(run.resolve("stats.csv"));
        Files.write(run.resolve("stats.csv"), stats.subList(0, stats.size() - 1));
        GeneticReanimation.Result resume = GeneticReanimation.run("evolve", "--resume", run.toString());
        assertThat(resume.exitCode()).as(resume.err()).isZero();
        assertThat(Files.readAllLines(run.resolve("best-1.txt")).get(3)).isEqualTo("#   task jump, fitness in px");
    }

    @Test
    void aGenomeFileReadWithTheBuiltInDefaultsTakesItsOwnTaskAndReplaysExactly() throws Exception {
        Path run = SMALL.and("--task", "jump", "--lifespan", "4000", "--generations", "1").into(temp.resolve("jump"));
        Path alone = Files.createDirectories(temp.resolve("alone")).resolve("leaper.txt");
        Files.copy(run.resolve("best-0.txt"), alone);
        GeneticReanimation.Result replay = GeneticReanimation.run("replay", alone.toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        assertThat(replay.out()).contains("task jump as the file says").contains("task: jump (px)")
                .contains("exact match");
    }

    @Test
    void anEditedTaskLineIsRefusedWithItsLine() throws Exception {
        Path run = SMALL.and("--task", "jump", "--generations", "1").into(temp.resolve("edited"));
        Path best = run.resolve("best-0.txt");
        Files.writeString(best, Files.readString(best).replace("task jump,", "task fly,"));
        GeneticReanimation.Result replay = GeneticReanimation.run("replay", best.toString(), "--headless");
        assertThat(replay.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(replay.err().strip()).isEqualTo(best + ":4: names no known task 'fly' (one of distance, jump,"
                + " climb, follow, distance-per-energy)");
    }

    @Test
    void aFollowReplaySaysTheTargetsReachedOnEachSideAndAnotherSeedMovesThem() throws Exception {
        Path run = SMALL.and("--task", "follow", "--lifespan", "1000", "--follow-period", "100", "--generations", "1")
                .into(temp.resolve("follow"));
        String best = run.resolve("best-0.txt").toString();
        GeneticReanimation.Result own = GeneticReanimation.run("replay", best, "--headless", "--check");
        assertThat(own.exitCode()).as(own.err()).isZero();
        assertThat(own.out()).containsPattern("follow targets reached \\(closed half the distance before it moved\\):"
                + " left \\d+ of \\d+ \\(.*\\), right \\d+ of \\d+ \\(.*\\)");
        GeneticReanimation.Result other = GeneticReanimation.run("replay", best, "--headless", "--follow-seed", "99");
        assertThat(other.exitCode()).as(other.err()).isZero();
        assertThat(other.out()).contains("follow seed 99");
        GeneticReanimation.Result checked = GeneticReanimation.run("replay", best, "--headless", "--check",
                "--follow-seed", "99");
        assertThat(checked.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(checked.err()).contains("--follow-seed re-scores on other targets").hasLineCount(1);
        GeneticReanimation.Result bad = GeneticReanimation.run("replay", best, "--headless", "--follow-seed", "x");
        assertThat(bad.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(bad.err()).hasLineCount(1);
    }
}
