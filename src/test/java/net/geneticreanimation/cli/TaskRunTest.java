package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.sim.Task;
import net.geneticreanimation.testing.Folders;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Every task through the real command line, on short lives: {@code evolve --task T --seed 1
 * --generations 5} the same on 1 and 2 threads, its {@code best-4.txt} replaying exactly, a run
 * killed with SIGKILL and resumed ending as the uninterrupted one, and bad values refused.
 */
class TaskRunTest {
    private static final SmallRuns.Evolve SMALL = SmallRuns.evolve("--seed", "1", "--generations", "5",
            "--population", "6", "--lifespan", "200");
    private static final int KILLED_GENERATIONS = 30;

    @TempDir
    Path temp;

    @Test
    void everyTaskIsTheSameOnOneAndTwoThreadsAndItsBestReplaysExactly() throws Exception {
        for (Task task : Task.ALL) {
            Path one = SMALL.and("--task", task.key(), "--threads", "1").into(temp.resolve(task.key() + "-1"));
            Path two = SMALL.and("--task", task.key(), "--threads", "2").into(temp.resolve(task.key() + "-2"));
            assertIdentical(one, two);
            assertThat(Files.readString(one.resolve("run.properties"))).contains("\ntask=" + task.key() + "\n");
            GeneticReanimation.Result replay = GeneticReanimation.run("replay", one.resolve("best-4.txt").toString(),
                    "--headless", "--check");
            assertThat(replay.exitCode()).as(task.key() + ": " + replay.out() + replay.err()).isZero();
            assertThat(replay.out()).contains("exact match").contains("task: " + task.key())
                    .contains("work of the drives: ");
        }
    }

    @Test
    void everyTaskKilledAndResumedEqualsAnUninterruptedRun() throws Exception {
        for (Task task : Task.ALL) {
            SMALL.and("--task", task.key(), "--population", "4", "--threads", "1")
                    .assertKilledAndResumedIsUninterrupted(KILLED_GENERATIONS, 3, temp.resolve(task.key()));
        }
    }

    /** A model 2 jump run keeps model 2's jump when resumed, killed or cut short, and model 3's differs from it. */
    @Test
    void aModelTwoJumpRunResumesAsModelTwo() throws Exception {
        SmallRuns.Evolve v2 = SMALL.and("--task", "jump", "--model", "2", "--population", "4", "--threads", "1");
        v2.assertKilledAndResumedIsUninterrupted(KILLED_GENERATIONS, 3, temp.resolve("v2"));
        assertThat(Files.readString(temp.resolve("v2/killed/run.properties"))).contains("\nmodel=2\n");

        Path whole = temp.resolve("v2/whole");
        Path cut = Folders.copy(whole, temp.resolve("v2-cut"));
        for (int g = 10; g < KILLED_GENERATIONS; g++) {
            Files.delete(cut.resolve("generation-" + g + ".txt"));
            Files.delete(cut.resolve("best-" + g + ".txt"));
        }
        List<String> stats = Files.readAllLines(cut.resolve("stats.csv"));
        Files.write(cut.resolve("stats.csv"), stats.subList(0, stats.size() - (KILLED_GENERATIONS - 10)));
        GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", cut.toString());
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        assertIdentical(cut, whole);

        Path v3 = SMALL.and("--task", "jump", "--population", "4", "--generations", Integer.toString(KILLED_GENERATIONS))
                .into(temp.resolve("v3"));
        assertThat(Files.readString(v3.resolve("run.properties"))).contains("\nmodel=3\n");
        assertThat(Files.readString(v3.resolve("stats.csv"))).isNotEqualTo(Files.readString(whole.resolve("stats.csv")));
    }

    @Test
    void climbWithoutATerrainGetsStepsUp() throws Exception {
        Path run = SMALL.and("--task", "climb", "--generations", "1").into(temp.resolve("climb"));
        assertThat(Files.readString(run.resolve("run.properties"))).contains("\nterrain=steps-up: ");
    }

    @Test
    void replayTaskReScoresUnderAnotherTaskButNotForACheck() throws Exception {
        Path run = SMALL.and("--generations", "1").into(temp.resolve("distance"));
        String best = run.resolve("best-0.txt").toString();
        GeneticReanimation.Result jump = GeneticReanimation.run("replay", best, "--headless", "--task", "jump");
        assertThat(jump.exitCode()).as(jump.err()).isZero();
        assertThat(jump.out()).contains("task: jump (px)").contains("under task jump");
        GeneticReanimation.Result checked = GeneticReanimation.run("replay", best, "--headless", "--check", "--task",
                "jump");
        assertThat(checked.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(checked.err()).contains("--task re-scores under another task").hasLineCount(1);
        GeneticReanimation.Result fly = GeneticReanimation.run("replay", best, "--headless", "--task", "fly");
        assertThat(fly.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(fly.err()).contains("--task must be one of distance, jump").hasLineCount(1);
    }

    @Test
    void compareOriginalRefusesARunOfAnotherTask() {
        Path run = SMALL.and("--task", "jump", "--generations", "1").into(temp.resolve("jump"));
        GeneticReanimation.Result result = GeneticReanimation.run("compare-original", run.toString(), "--generations",
                "0");
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).contains("is a run of task jump: the original's results are of task distance")
                .hasLineCount(1);
    }

    @Test
    void badTaskValuesAreRefusedInOneLine() {
        Path unmade = temp.resolve("unmade");
        GeneticReanimation.assertRefusedInOneLine("--task: task must be one of distance, jump, climb, follow,"
                + " distance-per-energy, was 'fly'", unmade, SMALL.and("--task", "fly").args(unmade));
        GeneticReanimation.assertRefusedInOneLine("--terrain: task climb needs a terrain that rises (such as"
                + " steps-up): on flat ground no height can be gained", unmade,
                SMALL.and("--task", "climb", "--terrain", "flat").args(unmade));
        GeneticReanimation.assertRefusedInOneLine("--follow-period: follow-period must be in 1..10000000, was 0",
                unmade, SMALL.and("--task", "follow", "--follow-period", "0").args(unmade));
    }
}
