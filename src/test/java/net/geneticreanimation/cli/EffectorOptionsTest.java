package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The bristles and joint strength settings from the command line: deterministic, replayable, checked. */
class EffectorOptionsTest {
    @TempDir
    Path temp;

    private static final SmallRuns.Evolve BRISTLED_STRONGER_WORMS = SmallRuns.evolve("--seed", "4", "--population", "5",
            "--lifespan", "400", "--generations", "4", "--setae", "5", "--joint-strength", "1.5");

    @Test
    void aBristledStrongerWormRunsTheSameOnOneAndTwoThreadsAndReplaysExactly() throws IOException {
        Path one = temp.resolve("one");
        Path two = temp.resolve("two");
        BRISTLED_STRONGER_WORMS.and("--threads", "1").into(one);
        BRISTLED_STRONGER_WORMS.and("--threads", "2").into(two);

        assertIdentical(two, one);
        assertThat(Files.readString(one.resolve(RunFolder.SETTINGS))).contains("\nsetae=5.0\n")
                .contains("\njoint-strength=1.5\n").contains("\nstrength-scales-with-gravity=false\n");
        Result replay = run("replay", one.resolve(RunFolder.bestFileName(3)).toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void bristlesChangeWhatTheWormsScore() throws IOException {
        Path bristled = temp.resolve("bristled");
        Path smooth = temp.resolve("smooth");
        BRISTLED_STRONGER_WORMS.into(bristled);
        BRISTLED_STRONGER_WORMS.and("--setae", "1").into(smooth);

        assertThat(Files.readString(bristled.resolve(RunFolder.STATS)))
                .isNotEqualTo(Files.readString(smooth.resolve(RunFolder.STATS)));
    }

    private void assertRefusedInOneLine(String expected, String... args) {
        GeneticReanimation.assertRefusedInOneLine(expected, temp.resolve("refused"), args);
    }

    @Test
    void noBristlesAtAllAreRefused() {
        assertRefusedInOneLine("--setae: setae must be in [0.01, 100.0], was 0.0",
                "evolve", "--setae", "0", "--out", temp.resolve("refused").toString());
    }

    @Test
    void aNegativeJointStrengthIsRefused() {
        assertRefusedInOneLine("--joint-strength: joint-strength must be in [0.01, 10.0], was -1.0",
                "evolve", "--joint-strength", "-1", "--out", temp.resolve("refused").toString());
    }

    @Test
    void aStrengthThatGravityScalesPastTheStableRangeIsRefused() {
        assertRefusedInOneLine("--joint-strength: joint-strength x gravity / 10 must be in [0.01, 10.0] with "
                        + "strength-scales-with-gravity=true, was 20.0",
                "evolve", "--gravity", "100", "--joint-strength", "2", "--strength-scales-with-gravity", "true",
                "--out", temp.resolve("refused").toString());
    }
}
