package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.testing.TestBodies;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** The body file and its inline form: what is written reads back to the same body; what is wrong names its line. */
class BodyFileTest {
    @TempDir
    Path temp;

    /** Every body the program ships (those in this build) and every test body. */
    static Stream<BodyDefinition> bodies() throws Exception {
        List<BodyDefinition> bodies = new ArrayList<>();
        for (String name : BodyFile.SHIPPED) {
            if (TestBodies.shipped(name)) {
                bodies.add(BodyFile.shipped(name));
            }
        }
        for (String name : TestBodies.NAMES) {
            bodies.add(BodyFile.read(TestBodies.path(name)));
        }
        return bodies.stream();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void aFormattedBodyReadsBackEqual(BodyDefinition body) throws Exception {
        Path file = Files.writeString(temp.resolve(body.name() + ".body"), BodyFile.format(body));

        assertThat(BodyFile.read(file)).isEqualTo(body);
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void anInlineBodyReadsBackEqualAndIsOneLine(BodyDefinition body) throws Exception {
        String inline = BodyFile.inline(body);

        assertThat(inline).doesNotContain("\n").startsWith(body.name() + ": part ");
        assertThat(BodyFile.isInline(inline)).isTrue();
        assertThat(BodyFile.parseInline(inline, "run.properties:3")).isEqualTo(body);
    }

    @Test
    void theShippedWormIsTheBuiltInWormOfFiveSegments() {
        assertThat(BodyFile.shipped("worm")).isEqualTo(BodyDefinition.WORM).isEqualTo(BodyDefinition.chain(5));
        assertThat(BodyFile.shipped("worm").isWorm()).isTrue();
        assertThat(BodyFile.shipped("snake-12").isWorm()).as("a body of its own name").isFalse();
        assertThat(BodyFile.shipped("snake-12").named("worm")).isEqualTo(BodyDefinition.chain(12));
    }

    @Test
    void rotationsDensitiesDrivesAndLimitsSurviveTheRoundTrip() throws Exception {
        BodyDefinition starfish = BodyFile.read(TestBodies.path("test-starfish"));
        BodyDefinition quadruped = BodyFile.read(TestBodies.path("test-quadruped"));

        assertThat(starfish.part(4).angle()).isEqualTo(0.7853981633974483);
        assertThat(BodyFile.format(starfish)).contains("part down-right 24 6 -229.5 170.5 angle 0.7853981633974483\n");
        assertThat(BodyFile.format(quadruped)).contains("joint fl-hip torso fl-upper -210 148.5 drive servo limits -1 1\n",
                "joint fl-knee fl-upper fl-lower -210 171.5\n", "track torso\n");
        BodyDefinition dense = readText("dense", "part a 20 10 -300 170 density 2.5\npart b 20 10 -270 170\n"
                + "joint j a b -285 170\ntrack b\n");
        assertThat(BodyFile.format(dense)).startsWith("part a 20 10 -300 170 density 2.5\n");
        assertThat(readText("again", BodyFile.format(dense)).named("dense")).isEqualTo(dense);
    }

    @Test
    void commentsBlankLinesWindowsLineEndingsAndAByteOrderMarkAreRead() throws Exception {
        byte[] text = ("\u00ef\u00bb\u00bf# two parts\r\n\r\npart a 20 10 -300 170\r\n  part b 20 10 -270 170  \r\n"
                + "\tjoint j a b -285 170\r\ntrack b\r\n\r\n").getBytes(StandardCharsets.ISO_8859_1);
        BodyDefinition body = BodyFile.read(Files.write(temp.resolve("two.body"), text));

        assertThat(body.partCount()).isEqualTo(2);
        assertThat(body.name()).isEqualTo("two");
        assertThat(body.tracked()).isEqualTo(1);
    }

    @Test
    void aBodyIsNamedAfterItsFileOrBodyWhenTheFileNameIsNoName() throws Exception {
        String text = "part a 20 10 -300 170\npart b 20 10 -270 170\njoint j a b -285 170\ntrack b\n";
        assertThat(BodyFile.read(Files.writeString(temp.resolve("my-animal.body"), text)).name()).isEqualTo("my-animal");
        assertThat(BodyFile.read(Files.writeString(temp.resolve("9 lives.body"), text)).name()).isEqualTo("body");
    }

    @Test
    void anInlineBodysProblemNamesItsLineOfTheDefinition() {
        assertThatThrownBy(() -> BodyFile.parseInline("x: part a 20 10 -300 170; part b 20 10 -290 170; "
                + "joint j a b -285 170; track a", "run/run.properties:4"))
                .isInstanceOf(InvalidSettingException.class)
                .hasMessageContaining("body x, line 2 of its definition: part b overlaps part a at rest");
    }

    @Test
    void aSecondTrackLineAndBadValuesAfterAKeyAreRefused() {
        String two = "part a 20 10 -300 170\npart b 20 10 -270 170\njoint j a b -285 170\n";
        assertProblem(two + "track a\ntrack b\n", 5, "a second track line (the first is line 4)");
        assertProblem(two.replace("-285 170\n", "-285 170 drive\n") + "track a\n", 3,
                "drive needs a name after it: original, servo, revolute-spring, muscle");
        assertProblem(two.replace("-285 170\n", "-285 170 limits 1\n") + "track a\n", 3,
                "limits needs two angles after it, LOWER UPPER in radians");
        assertProblem(two.replace("-285 170\n", "-285 170 drive servo drive servo\n") + "track a\n", 3,
                "drive is given twice");
        assertProblem(two.replace("part a 20 10 -300 170", "part a 20 10 -300 170 colour red") + "track a\n", 1,
                "'colour' is not something a part has: angle or density");
        assertProblem(two.replace("part a 20 10 -300 170", "part a 20 10 -300") + "track a\n", 1,
                "a part line is 'part NAME WIDTH HEIGHT X Y [angle A] [density D]'");
        assertProblem(two.replace("part b 20 10 -270 170", "part b 20 10 -270 170 density 0") + "track a\n", 2,
                "part b: density must be in 0.01..100 (the worm's segments: 1), was 0");
    }

    @Test
    void aFileFarLargerThanABodyIsRefused() throws Exception {
        Path big = Files.writeString(temp.resolve("big.body"), "#".repeat((int) BodyFile.MAX_BYTES + 1));
        assertThatThrownBy(() -> BodyFile.read(big)).isInstanceOf(InputFileException.class);
    }

    private void assertProblem(String text, int line, String problem) {
        Path file = temp.resolve("bad.body");
        assertThatThrownBy(() -> BodyFile.read(Files.writeString(file, text)))
                .isInstanceOfSatisfying(InputFileException.class, e -> {
                    assertThat(e.line()).isEqualTo(line);
                    assertThat(e.problem()).isEqualTo(problem);
                });
    }

    private BodyDefinition readText(String name, String text) throws Exception {
        return BodyFile.read(Files.writeString(temp.resolve(name + ".body"), text));
    }
}
