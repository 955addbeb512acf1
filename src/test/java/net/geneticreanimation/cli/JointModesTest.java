package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** Every joint keeps the contracts: any thread count gives the same bytes, replays are exact, resume after a kill is exact. */
class JointModesTest {
    private static final int GENERATIONS = 30;

    @TempDir
    Path temp;

    private static SmallRuns.Evolve evolve(JointKind joint) {
        return SmallRuns.evolve("--joint", joint.key(), "--seed", "3", "--population", "5", "--lifespan", "300",
                "--mutation-rate", "0.2", "--generations", Integer.toString(GENERATIONS));
    }

    private static List<Path> files(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            return files.sorted().toList();
        }
    }

    @ParameterizedTest
    @EnumSource(JointKind.class)
    void oneAndTwoThreadsGiveTheSameBytesAndEveryBestReplaysExactly(JointKind joint) throws IOException {
        Path one = temp.resolve("one");
        Path two = temp.resolve("two");
        evolve(joint).and("--threads", "1").into(one);
        evolve(joint).and("--threads", "2").into(two);

        assertIdentical(two, one);
        assertThat(Files.readString(one.resolve(RunFolder.SETTINGS))).contains("\njoint=" + joint.key() + "\n");
        for (Path file : files(one)) {
            assertThat(Files.readString(file)).as(file.toString()).doesNotContainIgnoringCase("nan");
        }
        for (int g = 0; g < GENERATIONS; g += 7) {
            Result replay = run("replay", one.resolve(RunFolder.bestFileName(g)).toString(), "--headless", "--check");
            assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        }
    }

    @ParameterizedTest
    @EnumSource(JointKind.class)
    void aKilledRunResumesToTheBytesOfAnUninterruptedOne(JointKind joint) throws Exception {
        Path uninterrupted = temp.resolve("uninterrupted");
        evolve(joint).and("--threads", "1").into(uninterrupted);
        Path folder = Files.createDirectories(temp.resolve("killed"));
        Process process = GeneticReanimation.start(temp.resolve("logs"), evolve(joint).and("--threads", "2").args(folder));
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.generationFileName(5), process::isAlive)).isTrue();
        process.destroyForcibly();
        process.waitFor();

        Result resumed = run("evolve", "--resume", folder.toString());

        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        assertIdentical(folder, uninterrupted);
    }

    @Test
    void anUnknownJointIsAUsageErrorNamingTheChoices() {
        Result result = run("evolve", "--joint", "hinge", "--generations", "1");

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).contains("--joint").contains("joint must be one of original, servo, revolute-spring, muscle, "
                + "was 'hinge'").doesNotContain("Exception");
    }

    @Test
    void helpNamesTheJointsAndTheDefaultTheOriginals() {
        Result result = run("evolve", "--help");

        assertThat(result.out()).contains("--joint=KIND").contains("original").contains("revolute-spring")
                .containsPattern("default:\\s+original\\)");
    }
}
