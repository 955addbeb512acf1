package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code follow-varies=generation} through the real command line: each generation's own follow
 * targets, the same folder on 1 and 2 threads, every best and a whole generation replaying exactly
 * on its generation's targets, a run killed with SIGKILL and resumed ending as the uninterrupted
 * one, and the setting refused with another task.
 */
class FollowVariesRunTest {
    private static final SmallRuns.Evolve SMALL = SmallRuns.evolve("--seed", "1", "--generations", "3",
            "--population", "6", "--lifespan", "800", "--task", "follow");
    private static final SmallRuns.Evolve VARIED = SMALL.and("--follow-varies", "generation");

    @TempDir
    Path temp;

    @Test
    void aRunWithTargetsDrawnAnewEachGenerationIsTheSameOnOneAndTwoThreadsAndReplaysExactly() throws Exception {
        Path one = VARIED.and("--threads", "1").into(temp.resolve("one"));
        Path two = VARIED.and("--threads", "2").into(temp.resolve("two"));
        Path never = SMALL.and("--threads", "1").into(temp.resolve("never"));

        assertIdentical(one, two);
        assertThat(Files.readString(one.resolve("run.properties"))).contains("\nfollow-varies=generation\n");
        assertThat(Files.readString(never.resolve("run.properties"))).contains("\nfollow-varies=never\n");
        assertThat(Files.readString(one.resolve("stats.csv"))).isNotEqualTo(Files.readString(never.resolve("stats.csv")));
        for (int g = 0; g < 3; g++) {
            GeneticReanimation.Result replay = GeneticReanimation.run("replay", one.resolve("best-" + g + ".txt")
                    .toString(), "--headless", "--check");
            assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
            assertThat(replay.out()).contains("generation " + g + "'s targets").contains("exact match");
        }
        GeneticReanimation.Result all = GeneticReanimation.run("replay", one.resolve("generation-2.txt").toString(),
                "--headless", "--all", "--check");
        assertThat(all.exitCode()).as(all.err()).isZero();
        assertThat(all.err()).contains("generation 2's targets").contains("every recomputed fitness matches");

        // A copy whose name gives no generation is re-scored on fixed targets or under another task.
        Path copy = Files.copy(one.resolve("best-2.txt"), one.resolve("copy.txt"));
        GeneticReanimation.Result heldOut = GeneticReanimation.run("replay", copy.toString(), "--headless",
                "--follow-seed", "1001");
        assertThat(heldOut.exitCode()).as(heldOut.err()).isZero();
        assertThat(heldOut.out()).contains("follow seed 1001");
        GeneticReanimation.Result distance = GeneticReanimation.run("replay", copy.toString(), "--headless",
                "--task", "distance");
        assertThat(distance.exitCode()).as(distance.err()).isZero();
        assertThat(distance.out()).contains("task: distance");
    }

    @Test
    void aRunKilledAndResumedEqualsAnUninterruptedRun() throws Exception {
        VARIED.and("--population", "4", "--lifespan", "200", "--threads", "1")
                .assertKilledAndResumedIsUninterrupted(30, 3, temp.resolve("killed"));
    }

    @Test
    void targetsDrawnAnewNeedTheFollowTask() {
        Path unmade = temp.resolve("unmade");
        GeneticReanimation.assertRefusedInOneLine("--follow-varies: follow-varies=generation draws the follow task's"
                + " targets anew, but the task is distance (give task=follow)", unmade,
                VARIED.and("--task", "distance").args(unmade));
    }
}
