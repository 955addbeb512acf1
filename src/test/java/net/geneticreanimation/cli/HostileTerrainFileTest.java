package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import net.geneticreanimation.testing.GeneticReanimation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.DisabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Hostile terrain files through the real command line, {@code evolve --terrain FILE --out DIR}:
 * each is refused with one line naming the file, the line and the problem, exit 2, no stack
 * trace, and no run folder made.
 */
class HostileTerrainFileTest {
    @TempDir
    Path temp;

    static Stream<Arguments> hostileFiles() {
        StringBuilder tooMany = new StringBuilder();
        for (int i = 0; i <= 20_000; i++) {
            tooMany.append("point ").append(i).append(" 190\n");
        }
        return Stream.of(
                Arguments.of("an empty file", "", ": has no point or generator lines: a terrain needs at least one"
                        + " (docs/terrains.md)"),
                Arguments.of("comments only", "# nothing\n\n", ": has no point or generator lines: a terrain needs at"
                        + " least one (docs/terrains.md)"),
                Arguments.of("x going backwards", "point 0 190\npoint 100 180\npoint 50 170\n", ":3: x goes backwards"
                        + " (50.0 after 100.0): the ground is a profile from left to right, with no overhang"),
                Arguments.of("three points at one x", "point 0 190\npoint 0 180\npoint 0 170\n", ":3: a third point"
                        + " at x = 0.0: a vertical face has two"),
                Arguments.of("points less than 1 px apart", "point 0 190\npoint 0.5 180\n", ":2: x is less than 1.0"
                        + " px from the point before: make it a vertical face (the same x) or move it"),
                Arguments.of("NaN", "point 0 NaN\n", ":1: y must be a finite number, was 'NaN'"),
                Arguments.of("1e308", "point 0 1e308\n", ":1: y must be within 5000.0 px of the ground's top (190),"
                        + " was 1.0E308"),
                Arguments.of("a number too large for a double", "point 1e400 190\n",
                        ":1: x must be a finite number, was '1e400'"),
                Arguments.of("x off the ground", "point 90000 190\n", ":1: x must be on the ground, in [-3600.0,"
                        + " 76400.0], was 90000.0"),
                Arguments.of("more points than the limit", tooMany.toString(), ":20001: more than 20000 points, the"
                        + " most a terrain may have"),
                Arguments.of("the start inside the ground", "point -300 150\npoint 100 190\n", ":1: the start inside"
                        + " the ground: the ground must be level from the wall to x = -220.0, where the animal starts,"
                        + " and rises here"),
                Arguments.of("a gap under the start", "point -300 250\npoint 100 190\n", ":1: a gap under the start:"
                        + " the ground must be level from the wall to x = -220.0, where the animal starts, and falls"
                        + " here"),
                Arguments.of("a gap generator under the start", "gap width 30 at -300\n", ":1: a gap under the start:"
                        + " at (-300.0) must be at least -220.0, where the start ends"),
                Arguments.of("a hurdle at the start", "hurdle height 10 at -250\n", ":1: the start inside the ground:"
                        + " at (-250.0) must be at least -220.0, where the start ends"),
                Arguments.of("a start too low", "point -400 300\npoint 100 300\n", ":1: the start must be in [-50.0,"
                        + " 190.0] (the wall's foot), was y = 300.0"),
                Arguments.of("an unknown generator", "volcano height 50\n", ":1: 'volcano' is no kind of line: a"
                        + " terrain file has seed, point and generator lines, the generators being hills, rough,"
                        + " steps-up, steps-down, gap, hurdle, slope"),
                Arguments.of("a generator with a missing value", "hills amplitude 20\n", ":1: hills needs a value"
                        + " 'wavelength' (hills amplitude N wavelength N from N to N)"),
                Arguments.of("a generator with a negative value", "gap width -5 at 100\n", ":1: gap width must be in"
                        + " [5, 1000], was -5"),
                Arguments.of("a value that is no number", "hurdle height tall at 100\n", ":1: hurdle height must be a"
                        + " finite number, was 'tall'"),
                Arguments.of("a name without a value", "slope grade\n", ":1: slope takes NAME VALUE pairs; 'grade'"
                        + " has no value"),
                Arguments.of("an unknown value name", "slope grade 0.1 steepness 3\n", ":1: slope has no value"
                        + " 'steepness'; its values are grade, from, to"),
                Arguments.of("a value given twice", "slope grade 0.1 grade 0.2\n", ":1: slope gives grade twice"),
                Arguments.of("a count that is not whole", "steps-up height 5 width 50 count 2.5\n", ":1: steps-up"
                        + " count must be a whole number, was 2.5"),
                Arguments.of("to before from", "slope grade 0.1 from 500 to 100\n", ":1: to (100.0) must be beyond"
                        + " from (500.0)"),
                Arguments.of("hills shorter than a wavelength", "hills amplitude 10 wavelength 400 from 0 to 100\n",
                        ":1: to - from (100.0) must be at least one wavelength (400.0)"),
                Arguments.of("a feature beyond the ground's end", "gap width 20 at 70000 every 1000 count 100\n",
                        ":1: ends at x = 169020.0, beyond the ground's end at 76400.0"),
                Arguments.of("gaps that overlap", "gap width 50 at 0 every 20 count 3\n", ":1: every (20.0) must be"
                        + " more than the width when count is above 1"),
                Arguments.of("ground taken too far down", "slope grade -1 from 0 to 20000\n", ":1: the features take"
                        + " the ground to y = 20190.0, more than 5000.0 px from the ground's top (190)"),
                Arguments.of("a second seed line", "seed 1\nseed 2\nslope grade 0.1\n", ":2: a second seed line (the"
                        + " first is line 1)"),
                Arguments.of("a seed that is no whole number", "seed one\nslope grade 0.1\n", ":1: a seed line is"
                        + " 'seed N', N a whole number"),
                Arguments.of("a point line of one number", "point 100\n", ":1: a point line is 'point X Y', in"
                        + " pixels"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("hostileFiles")
    void isRefusedInOneLineNamingItsLine(String what, String text, String expected) throws Exception {
        Path file = Files.writeString(temp.resolve("hostile.terrain"), text);
        Path out = temp.resolve("run");

        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--terrain", file.toString(), "--out",
                out.toString(), "--generations", "1");

        assertRefused(result, file + expected);
        assertThat(out).as("no run folder").doesNotExist();
    }

    @Test
    void aBinaryFileIsRefusedAtItsFirstLine() throws Exception {
        byte[] bytes = new byte[4096];
        new SplittableRandom(5).nextBytes(bytes);
        bytes[0] = 1;
        Path file = Files.write(temp.resolve("junk.terrain"), bytes);
        Path out = temp.resolve("run");

        assertRefused(GeneticReanimation.run("evolve", "--terrain", file.toString(), "--out", out.toString()),
                file + ":1: holds a character that is not printable ASCII");
        assertThat(out).doesNotExist();
    }

    @Test
    void aFolderAndAMissingFileAreRefused() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("folder.terrain"));
        Path out = temp.resolve("run");
        assertRefused(GeneticReanimation.run("evolve", "--terrain", folder.toString(), "--out", out.toString()),
                folder + ": is a folder, not a terrain file");
        assertRefused(GeneticReanimation.run("evolve", "--terrain", temp.resolve("none.terrain").toString(), "--out",
                out.toString()), temp.resolve("none.terrain") + ": no such file");
        assertRefused(GeneticReanimation.run("evolve", "--terrain", "mountains", "--out", out.toString()),
                "--terrain: terrain must be a shipped terrain (flat, hills, rough, steps-up, stairs-down, gaps, hurdles,"
                        + " slope-up, slope-down) or a terrain file, was 'mountains'");
        assertThat(out).doesNotExist();
    }

    @Test
    @DisabledOnOs(OS.WINDOWS)
    void aFifoIsRefusedWithoutWaitingForAWriter() throws Exception {
        Path fifo = temp.resolve("pipe.terrain");
        Process mkfifo = new ProcessBuilder("mkfifo", fifo.toString()).start();
        assertThat(mkfifo.waitFor()).isZero();
        Path out = temp.resolve("run");

        assertRefused(GeneticReanimation.run("evolve", "--terrain", fifo.toString(), "--out", out.toString()),
                fifo + ": is not a regular file (a FIFO, device or socket); a terrain file must be one (a pipe is"
                        + " read when given as /dev/stdin or <(command))");
        assertThat(out).doesNotExist();
    }

    @Test
    void aBadTerrainInASettingsFileIsRefusedAtItsOwnLine() throws Exception {
        Path terrain = Files.writeString(temp.resolve("bad.terrain"), "# a comment\nslope grade 3\n");
        Path config = Files.writeString(temp.resolve("world.properties"), "terrain=" + terrain + "\n");
        Path out = temp.resolve("run");

        assertRefused(GeneticReanimation.run("evolve", "--config", config.toString(), "--out", out.toString()),
                terrain + ":2: slope grade must be in [-1, 1], was 3");
        assertThat(out).doesNotExist();
    }

    private static void assertRefused(GeneticReanimation.Result result, String line) {
        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).isEqualTo(line);
        assertThat(result.err()).hasLineCount(1).doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(result.out()).isEmpty();
    }
}
