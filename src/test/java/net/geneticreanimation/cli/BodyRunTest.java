package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import net.geneticreanimation.testing.TestBodies;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.FieldSource;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * What issue 24 must show, through the real command line: {@code evolve --body NAME --seed 1
 * --generations 5} writes the same bytes on 1 and 2 threads and its best replays exactly, for
 * every shipped body; the body file of docs/bodies.md, written by hand from the docs, evolves
 * and replays exactly; and a run keeps its body, so it still replays exactly when the file it
 * came from is changed or deleted. Shorter lives than the default keep it quick.
 */
class BodyRunTest {
    private static final String LIFESPAN = "400";

    @TempDir
    Path temp;

    static Stream<String> shippedBodies() {
        return BodyFile.SHIPPED.stream();
    }

    @ParameterizedTest
    @MethodSource("shippedBodies")
    void aShippedBodyEvolvesToTheSameBytesOnOneAndTwoThreadsAndReplaysExactly(String body) {
        assumeTrue(TestBodies.shipped(body), "the shipped body " + body + " is not in this build yet");
        assertEvolvesAndReplays(body);
    }

    @Test
    void aTestQuadrupedOfTheShippedPlanDoesTheSame() {
        assertEvolvesAndReplays(TestBodies.path("test-quadruped").toString());
    }

    private void assertEvolvesAndReplays(String body) {
        SmallRuns.Evolve run = SmallRuns.evolve("--body", body, "--seed", "1", "--generations", "5", "--lifespan",
                LIFESPAN);
        Path one = run.and("--threads", "1").into(temp.resolve("one"));
        Path two = run.and("--threads", "2").into(temp.resolve("two"));

        assertIdentical(two, one);
        assertReplaysExactly(one.resolve(RunFolder.bestFileName(4)));
    }

    @Test
    void theBodyFileOfTheDocsWrittenByHandEvolvesAndReplaysExactly() throws Exception {
        Path file = Files.writeString(temp.resolve("my.body"), docsExample());

        GeneticReanimation.Result result = GeneticReanimation.run("evolve", "--body", file.toString(), "--seed", "3",
                "--generations", "4", "--lifespan", LIFESPAN, "--inputs", "height,contact", "--out",
                temp.resolve("run").toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).startsWith("Evolving 4 generations of 10 animals (seed 3, ");
        Path run = temp.resolve("run");
        // As docs/bodies.md works it out: 2 heights and 3 contacts in, 2 joints out, one free node.
        assertThat(Files.readAllLines(run.resolve(RunFolder.bestFileName(3))).get(4)).isEqualTo("36");
        assertThat(Files.readAllLines(run.resolve(RunFolder.SETTINGS))).contains("body=my: part tail 20 10 -330 170; "
                + "part trunk 30 12 -295 169 density 2; part head 20 10 -260 170; joint hip tail trunk -315 170; "
                + "joint neck trunk head -275 170 drive servo limits -1.2 1.2; track head");
        assertReplaysExactly(run.resolve(RunFolder.bestFileName(3)));
    }

    @Test
    void aRunReplaysExactlyAfterItsBodyFileIsChangedOrDeleted() throws Exception {
        Path file = Files.writeString(temp.resolve("mine.body"), docsExample());
        Path run = SmallRuns.evolve("--body", file.toString(), "--seed", "5", "--generations", "3", "--lifespan",
                LIFESPAN).into(temp.resolve("run"));
        Path best = run.resolve(RunFolder.bestFileName(2));

        // The trunk twice as heavy and the neck free: another animal, were the file read again.
        Files.writeString(file, docsExample().replace("density 2", "density 4").replace(" drive servo limits -1.2 1.2",
                ""));
        assertReplaysExactly(best);
        Files.delete(file);
        assertReplaysExactly(best);
        GeneticReanimation.Result all = GeneticReanimation.run("replay", run.resolve(RunFolder.generationFileName(2))
                .toString(), "--all", "--headless", "--check");
        assertThat(all.exitCode()).as(all.err()).isZero();
        assertThat(all.err()).contains("10 animals, 0 failed", "every recomputed fitness matches the recorded one exactly");
    }

    private static void assertReplaysExactly(Path best) {
        GeneticReanimation.Result replay = GeneticReanimation.run("replay", best.toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    /** The complete example of docs/bodies.md: the fenced block that starts with "# my.body". */
    private static String docsExample() throws Exception {
        String docs = Files.readString(Path.of("docs", "bodies.md"));
        Matcher block = Pattern.compile("```text\n(# my\\.body.*?)```", Pattern.DOTALL).matcher(docs);
        assertThat(block.find()).as("docs/bodies.md shows the example").isTrue();
        return block.group(1);
    }

    /** Moved here from io.ShippedBodiesTest: the shipped bodies through the real evolve and replay commands. */
    @ParameterizedTest
    @FieldSource("net.geneticreanimation.io.BodyFile#SHIPPED")
    void everyShippedBodyEvolvesOnAnyThreadsAndItsBestReplaysExactly(String name) throws java.io.IOException {
        SmallRuns.Evolve evolve = SmallRuns.evolve("--body", name, "--seed", "3", "--population", "4", "--lifespan",
                "400", "--generations", "2");
        Path run = evolve.and("--threads", "1").into(temp.resolve(name));
        assertIdentical(evolve.and("--threads", "2").into(temp.resolve(name + "-two-threads")), run);

        BodyDefinition body = BodyFile.shipped(name);
        assertThat(Files.readAllLines(run.resolve(RunFolder.SETTINGS))).as("the run keeps the whole body, the worm its name")
                .contains("body=" + (body.isWorm() ? "worm" : BodyFile.inline(body)));
        List<String> stats = Files.readAllLines(run.resolve(RunFolder.STATS));
        assertThat(stats).hasSize(3);
        assertThat(stats.subList(1, stats.size())).as("failed simulations").allMatch(line -> line.endsWith(",0"));
        GeneticReanimation.Result replay = GeneticReanimation.run("replay",
                run.resolve(RunFolder.bestFileName(1)).toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }
}
