package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code replay} of an animal of a body file: its trace has a column per part and per joint,
 * named by them; {@code --all} and {@code --gif} work for it as for the worm.
 */
class AnyBodyReplayTest {
    private static final int LIFESPAN = 60;

    @TempDir
    static Path dir;
    private static Path run;

    @BeforeAll
    static void evolveOneShortGeneration() throws IOException {
        Path body = Files.writeString(dir.resolve("three.body"), net.geneticreanimation.testing.TestBodies.THREE_PARTS);
        run = dir.resolve("run");
        Result evolve = run("evolve", "--body", body.toString(), "--seed", "1", "--generations", "1", "--population", "6",
                "--lifespan", Integer.toString(LIFESPAN), "--threads", "1", "--out", run.toString());
        assertThat(evolve.exitCode()).as(evolve.err()).isZero();
    }

    @Test
    void theTraceNamesItsColumnsByThePartsAndJoints() throws IOException {
        Path trace = dir.resolve("trace.csv");
        Result replay = run("replay", run.resolve("best-0.txt").toString(), "--headless", "--check", "--trace",
                trace.toString());

        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
        List<String> lines = Files.readAllLines(trace);
        assertThat(lines).hasSize(LIFESPAN + 1);
        assertThat(lines.get(0)).isEqualTo("step,fitness,x_torso,y_torso,angle_torso,x_head,y_head,angle_head,"
                + "x_tail,y_tail,angle_tail,gap_neck,gap_hip,work_px");
        String[] first = lines.get(1).split(",");
        assertThat(first).hasSize(14);
        // The servo's hip is a pivot at the joint's point, 2 px from the torso's end and 9.7 px from the
        // tail's: however it bends, its gap stays between their difference and their sum.
        for (String line : lines.subList(1, lines.size())) {
            assertThat(Double.parseDouble(line.split(",")[12])).isBetween(7.7 - 0.5, 11.7 + 0.5);
        }
    }

    @Test
    void theWormsTraceHeaderKeepsItsNumberedColumns() {
        assertThat(ReplayCommand.traceHeader(BodyDefinition.chain(3)))
                .isEqualTo("step,fitness,x0,y0,angle0,x1,y1,angle1,x2,y2,angle2,gap0,gap1,work_px\n");
    }

    @Test
    void replayAllAndTheGifWorkForTheBody() throws IOException {
        Result all = run("replay", run.resolve("generation-0.txt").toString(), "--headless", "--all", "--check");
        assertThat(all.exitCode()).as(all.out() + all.err()).isZero();
        assertThat(all.out().lines().count()).as("the header and one line per individual").isEqualTo(7);
        assertThat(all.err()).contains("every recomputed fitness matches the recorded one exactly");

        Path gif = dir.resolve("three.gif");
        Result recorded = run("replay", run.resolve("best-0.txt").toString(), "--gif", gif.toString(), "--check");
        assertThat(recorded.exitCode()).as(recorded.out() + recorded.err()).isZero();
        assertThat(ImageIO.read(gif.toFile()).getWidth()).isEqualTo(480);
    }
}
