package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.TestBodies;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Hostile body files through the real command line, {@code evolve --body FILE --out DIR}: each
 * is refused with one line naming the file, the line and the problem, exit 2, no stack trace,
 * and no run folder made.
 */
class HostileBodyFileTest {
    /** Two parts of the worm's, 10 px apart, and the joint in the middle of their gap. */
    private static final String A = "part a 20 10 -300 170\n";
    private static final String B = "part b 20 10 -270 170\n";
    private static final String J = "joint j a b -285 170\n";

    @TempDir
    Path temp;

    static Stream<Arguments> hostileFiles() {
        StringBuilder seventeen = new StringBuilder();
        for (int i = 0; i < 17; i++) {
            seventeen.append("part s").append(i).append(" 20 10 ").append(-360 + 30 * i).append(" 170\n");
        }
        return Stream.of(
                Arguments.of("unknown part", A + B + "joint j a c -285 170\ntrack a\n",
                        ":3: there is no part 'c' above this line"),
                Arguments.of("a joint to itself", A + B + "joint j a a -285 170\ntrack a\n",
                        ":3: joint j joins part a to itself"),
                Arguments.of("parts not connected", A + B + "part c 20 10 -200 170\n" + J + "track a\n",
                        ":3: part c is not joined to part a: the parts must be one body; it has 1 joint for 3 parts,"
                                + " needs 2"),
                Arguments.of("overlapping parts at rest", A + "part b 20 10 -290 170\n" + J + "track a\n",
                        ":2: part b overlaps part a at rest"),
                Arguments.of("zero size", "part a 0 10 -300 170\n" + B + J + "track a\n",
                        ":1: part a: width and height must be in 1..400 px, were 0 and 10"),
                Arguments.of("negative size", A + "part b 20 -5 -270 170\n" + J + "track a\n",
                        ":2: part b: width and height must be in 1..400 px, were 20 and -5"),
                Arguments.of("too many parts", seventeen + "track s0\n",
                        ":17: a body has at most 16 parts: every part adds sensors, a joint and outputs to the brain,"
                                + " and the program is measured up to that size (docs/bodies.md)"),
                Arguments.of("a drive that does not exist", A + B + "joint j a b -285 170 drive piston\ntrack a\n",
                        ":3: there is no drive 'piston'; the drives are original, servo, revolute-spring, muscle"),
                Arguments.of("angle limits outside (-pi, pi]", A + B + "joint j a b -285 170 drive servo limits -4 1\n"
                        + "track a\n", ":3: joint j: angle limits must be in (-pi, pi] radians, was -4"),
                Arguments.of("angle limits without a drive that has them", A + B + "joint j a b -285 170 limits -1 1\n"
                        + "track a\n", ":3: joint j: angle limits need a drive that has them on the same line (servo,"
                        + " revolute-spring)"),
                Arguments.of("a loop", A + B + "part c 20 10 -285 150\n" + J + "joint k b c -275 157\n"
                        + "joint l c a -295 157\ntrack a\n",
                        ":6: joint l closes a loop: c and a are already joined (the joints must form a tree)"),
                Arguments.of("a joint point inside a part", A + B + "joint j a b -295 170\ntrack a\n",
                        ":3: joint j: its point (-295, 170) must lie in the gap between a and b, at least 1 px outside"
                                + " both; it is 0 px from a"),
                Arguments.of("a gap too wide", A + "part b 20 10 -230 170\njoint j a b -265 170\ntrack a\n",
                        ":3: joint j: the gap it bridges, 50 px from a to b, must be at most 20 px"),
                Arguments.of("a missing track line", A + B + J, ": has no track line: 'track PART' names the part whose"
                        + " travel is the fitness"),
                Arguments.of("a track line naming no part", A + B + J + "track z\n", ":4: there is no part 'z' above"
                        + " this line"),
                Arguments.of("a non-number", "part a 20 ten -300 170\n" + B + J + "track a\n",
                        ":1: height must be a finite decimal number, was 'ten'"),
                Arguments.of("a number too large for a double", "part a 1e400 10 -300 170\n" + B + J + "track a\n",
                        ":1: width must be a finite decimal number, was '1e400'"),
                Arguments.of("an angle outside (-pi, pi]", A + "part b 20 10 -270 170 angle 4\n" + J + "track a\n",
                        ":2: part b: angle must be in (-pi, pi] radians, was 4"),
                Arguments.of("a part below the ground", A + "part b 20 10 -270 195\n" + J + "track a\n",
                        ":2: part b reaches below the ground's top at y = 190 px"),
                Arguments.of("a part in the wall", "part a 20 10 -395 170\n" + "part b 20 10 -365 170\n"
                        + "joint j a b -380 170\ntrack a\n",
                        ":1: part a reaches into the wall, whose right face is at x = -390 px"),
                Arguments.of("two parts of one name", A + "part a 20 10 -270 170\ntrack a\n",
                        ":2: a second part called a"),
                Arguments.of("an unknown kind of line", A + B + J + "muscle j\ntrack a\n",
                        ":4: 'muscle' is no kind of line: a body file has part, joint and track lines"),
                Arguments.of("an empty file", "", ": has no part lines: a body needs at least 2 parts"),
                Arguments.of("one part only", A + "track a\n", ": a body needs at least 2 parts, has 1"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("hostileFiles")
    void isRefusedInOneLineNamingItsLine(String what, String text, String expected) throws Exception {
        Path file = Files.writeString(temp.resolve("hostile.body"), text);
        Path out = temp.resolve("run");

        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--body", file.toString(), "--out",
                out.toString(), "--generations", "1");

        assertRefused(result, file + expected);
        assertThat(out).as("no run folder").doesNotExist();
    }

    @Test
    void aBinaryFileIsRefusedAtItsFirstLine() throws Exception {
        byte[] bytes = new byte[4096];
        new SplittableRandom(5).nextBytes(bytes);
        bytes[0] = 1;
        Path file = Files.write(temp.resolve("junk.body"), bytes);
        Path out = temp.resolve("run");

        assertRefused(GeneticReanimation.run("evolve", "--body", file.toString(), "--out", out.toString()),
                file + ":1: holds a character that is not printable ASCII");
        assertThat(out).doesNotExist();
    }

    @Test
    void aFolderAndAMissingFileAreRefused() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("folder.body"));
        Path out = temp.resolve("run");
        assertRefused(GeneticReanimation.run("evolve", "--body", folder.toString(), "--out", out.toString()),
                folder + ": is a folder, not a body file");
        assertRefused(GeneticReanimation.run("evolve", "--body", temp.resolve("none.body").toString(), "--out",
                out.toString()), temp.resolve("none.body") + ": no such file");
        assertThat(out).doesNotExist();
    }

    @Test
    void segmentsWithABodyOfItsOwnAreRefusedNamingSegments() throws Exception {
        Path out = temp.resolve("run");
        assertRefused(GeneticReanimation.run("evolve", "--body", TestBodies.path("test-quadruped").toString(),
                "--segments", "7", "--out", out.toString()),
                "--segments: segments applies to body=worm only; body test-quadruped has its own parts");
        Path config = Files.writeString(temp.resolve("snake.properties"), "body=snake-12\nsegments=7\n");
        assertRefused(GeneticReanimation.run("evolve", "--config", config.toString(), "--out", out.toString()),
                config + ":2: segments applies to body=worm only; body snake-12 has its own parts");
        assertThat(out).doesNotExist();
    }

    @Test
    void theOriginalsJointOnLightPartsIsRefusedAboveWhatTheSweepFoundStable() {
        Path out = temp.resolve("run");
        String quadruped = TestBodies.path("test-quadruped").toString();
        assertRefused(GeneticReanimation.run("evolve", "--body", quadruped, "--joint-strength", "10", "--out",
                out.toString()), "--joint-strength: joint-strength must be at most 1.30 with the original's joint on"
                + " body test-quadruped, was 10.0: its part fl-lower weighs 0.360 of a worm segment, and the joint's"
                + " spring kicks a light part that much harder (docs/reliability.md)");
        assertThat(out).doesNotExist();
        // The same strength with servos everywhere, and the worm's range for the worm.
        GeneticReanimation.Result servos = GeneticReanimation.run("evolve", "--body", quadruped, "--joint-strength",
                "10", "--joint", "servo", "--generations", "1", "--population", "2", "--lifespan", "5", "--out",
                out.toString());
        assertThat(servos.exitCode()).as(servos.err()).isZero();
    }

    private static void assertRefused(GeneticReanimation.Result result, String line) {
        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).isEqualTo(line);
        assertThat(result.err()).hasLineCount(1).doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(result.out()).isEmpty();
    }
}
