package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.creature.Muscle;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** joint=muscle from the command line: the run of the issue, deterministic and replayable; bad values refused. */
class MuscleOptionsTest {
    @TempDir
    Path temp;

    private static final SmallRuns.Evolve BRISTLED_MUSCLE_WORMS = SmallRuns.evolve("--joint", "muscle", "--setae", "5",
            "--seed", "1", "--generations", "5");

    @Test
    void aBristledMuscleWormRunsTheSameOnOneAndTwoThreadsAndItsBestReplaysExactly() throws IOException {
        Path one = temp.resolve("one");
        Path two = temp.resolve("two");
        BRISTLED_MUSCLE_WORMS.and("--threads", "1").into(one);
        BRISTLED_MUSCLE_WORMS.and("--threads", "2").into(two);

        assertIdentical(two, one);
        assertThat(Files.readString(one.resolve(RunFolder.SETTINGS))).contains("\njoint=muscle\n")
                .contains("\nmuscle-strength=78.53981633974483\n").contains("\nsetae=5.0\n");
        // 4 height inputs, 8 muscle outputs, one free node: 9 nodes, 81 weights.
        assertThat(Files.readAllLines(one.resolve(RunFolder.bestFileName(4))).get(4).strip()).isEqualTo("81");
        Result replay = run("replay", one.resolve(RunFolder.bestFileName(4)).toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void theTraceGivesEveryGapsLengthWithinTheRopesLimit() throws IOException {
        Path run = temp.resolve("run");
        BRISTLED_MUSCLE_WORMS.and("--generations", "2", "--lifespan", "600").into(run);
        Path trace = temp.resolve("trace.csv");

        Result replay = run("replay", run.resolve(RunFolder.bestFileName(1)).toString(), "--headless", "--trace",
                trace.toString());

        assertThat(replay.exitCode()).as(replay.err()).isZero();
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines.get(0)).endsWith(",angle4,gap0,gap1,gap2,gap3,work_px");
        assertThat(lines).hasSize(601);
        double shortest = Double.POSITIVE_INFINITY;
        double longest = 0;
        for (String line : lines.subList(1, lines.size())) {
            String[] fields = line.split(",");
            for (int gap = 0; gap < 4; gap++) {
                double length = Double.parseDouble(fields[fields.length - 5 + gap]);
                shortest = Math.min(shortest, length);
                longest = Math.max(longest, length);
            }
        }
        assertThat(shortest).isGreaterThanOrEqualTo(0);
        assertThat(longest).isLessThanOrEqualTo(Muscle.MAX_LENGTH_PX + 0.5);
        // The muscles do change the gaps: not the fixed 10 px of a rod.
        assertThat(longest - shortest).isGreaterThan(1);
    }

    @Test
    void aRunFileWithoutMuscleStrengthMeansTheDefaultAndReplaysExactly() throws IOException {
        Path run = temp.resolve("run");
        SmallRuns.evolve("--seed", "2", "--generations", "2", "--population", "4", "--lifespan", "300").into(run);
        Path settings = run.resolve(RunFolder.SETTINGS);
        String text = Files.readString(settings);
        assertThat(text).contains("\nmuscle-strength=");
        Files.writeString(settings, text.replaceAll("\nmuscle-strength=[^\n]*", ""));

        Result replay = run("replay", run.resolve(RunFolder.bestFileName(1)).toString(), "--headless", "--check");

        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void muscleStrengthChangesWhatMuscleWormsScore() throws IOException {
        Path weak = temp.resolve("weak");
        Path strong = temp.resolve("strong");
        SmallRuns.Evolve shortRun = BRISTLED_MUSCLE_WORMS.and("--generations", "2", "--lifespan", "400");
        shortRun.and("--muscle-strength", "20").into(weak);
        shortRun.and("--muscle-strength", "200").into(strong);

        assertThat(Files.readString(weak.resolve(RunFolder.STATS)))
                .isNotEqualTo(Files.readString(strong.resolve(RunFolder.STATS)));
    }

    private void assertRefusedInOneLine(String expected, String... args) {
        GeneticReanimation.assertRefusedInOneLine(expected, temp.resolve("refused"), args);
    }

    @Test
    void aNegativeMuscleStrengthIsRefused() {
        assertRefusedInOneLine("--muscle-strength: muscle-strength must be in [0.01, 1000.0], was -1.0",
                "evolve", "--joint", "muscle", "--muscle-strength", "-1", "--out", temp.resolve("refused").toString());
    }

    @Test
    void aNegativeMuscleStrengthInAFileIsRefusedNamingTheLine() throws IOException {
        Path config = Files.writeString(temp.resolve("muscles.properties"), "joint=muscle\nmuscle-strength=-1\n");

        assertRefusedInOneLine(config + ":2: muscle-strength must be in [0.01, 1000.0], was -1.0",
                "evolve", "--config", config.toString(), "--out", temp.resolve("refused").toString());
    }

    @Test
    void aMisspeltJointIsRefused() {
        assertRefusedInOneLine("--joint: joint must be one of original, servo, revolute-spring, muscle, was 'muscles'",
                "evolve", "--joint", "muscles", "--out", temp.resolve("refused").toString());
    }

    @Test
    void aMuscleThatTheJointStrengthTakesPastTheRangeIsRefused() {
        assertRefusedInOneLine("--joint-strength: muscle-strength x the joint strength must be at most 1000.0, was 1500.0",
                "evolve", "--joint", "muscle", "--muscle-strength", "500", "--joint-strength", "3",
                "--out", temp.resolve("refused").toString());
    }
}
