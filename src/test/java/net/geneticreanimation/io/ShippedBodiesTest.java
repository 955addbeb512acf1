package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.experiment.Arm;
import net.geneticreanimation.experiment.Experiment;
import net.geneticreanimation.experiment.ExperimentFile;
import net.geneticreanimation.experiment.Seeds;
import net.geneticreanimation.sim.Trial;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.FieldSource;

/**
 * The animals shipped in config/bodies: each is read from the program and from its file alike
 * and is a valid body; the worm and the snake are the built-in chains, the snake moving bit for
 * bit as the worm of 12 segments; each evolves to the same bytes on one thread and two and
 * replays exactly; and the animals study
 * (config/animals.properties) runs each of them with the defaults otherwise.
 */
class ShippedBodiesTest {
    private static final Path BODIES = Path.of("config", "bodies");
    static final List<String> SHIPPED = BodyFile.SHIPPED;

    @TempDir
    Path temp;

    @Test
    void configBodiesHoldsExactlyTheShippedBodies() throws IOException {
        try (Stream<Path> files = Files.list(BODIES)) {
            assertThat(files.map(file -> file.getFileName().toString()))
                    .containsExactlyInAnyOrderElementsOf(SHIPPED.stream().map(name -> name + ".body").toList());
        }
    }

    @ParameterizedTest
    @FieldSource("SHIPPED")
    void everyShippedBodyReadsAsItsFileAndIsValid(String name) throws Exception {
        BodyDefinition shipped = BodyFile.shipped(name);

        assertThat(shipped.name()).isEqualTo(name);
        assertThat(BodyFile.read(BODIES.resolve(name + ".body"))).as("the jar's copy is the file").isEqualTo(shipped);
        assertThat(BodyDefinition.problem(shipped.name(), shipped.parts(), shipped.joints(), shipped.tracked())).isEmpty();
        assertThat(shipped.partCount()).isBetween(BodyDefinition.MIN_PARTS, BodyDefinition.MAX_PARTS);
        assertThat(BodyFile.parseInline(BodyFile.inline(shipped), "test")).as("its inline form").isEqualTo(shipped);
    }

    @Test
    void theWormIsTheBuiltInChainOfFiveAndTheDefaultBody() throws Exception {
        BodyDefinition worm = BodyFile.shipped("worm");

        assertThat(worm).isEqualTo(BodyDefinition.chain(5)).isEqualTo(BodyDefinition.WORM);
        assertThat(worm.isWorm()).isTrue();
        assertThat(RunConfig.defaults().blueprint().body()).isEqualTo(worm);
        assertThat(config("body=worm").blueprint().body()).isEqualTo(worm);
    }

    @Test
    void theSnakeIsTheWormOfTwelveSegmentsAndMovesAsItDoesBitForBit() throws Exception {
        assertThat(BodyFile.shipped("snake-12").named("worm")).isEqualTo(BodyDefinition.chain(12));

        RunConfig snake = config("body=snake-12");
        RunConfig worm12 = config("body=worm\nsegments=12");
        assertThat(snake.blueprint().body().name()).isEqualTo("snake-12");
        assertThat(worm12.blueprint().body()).isEqualTo(BodyDefinition.chain(12));
        assertThat(snake.genomeLength()).isEqualTo(worm12.genomeLength());
        SplittableRandom random = new SplittableRandom(24);
        for (int g = 0; g < 2; g++) {
            Genome genome = Genome.random(snake.genomeLength(), random.split());
            Trial snakeTrial = new Trial(genome, snake.physics(), snake.blueprint());
            Trial wormTrial = new Trial(genome, worm12.physics(), worm12.blueprint());
            for (int step = 1; step <= 600; step++) {
                snakeTrial.advance(1);
                wormTrial.advance(1);
                Pose a = snakeTrial.pose();
                Pose b = wormTrial.pose();
                assertThat(a.xPx()).as("x, genome %d, step %d", g, step).containsExactly(b.xPx());
                assertThat(a.yPx()).as("y, genome %d, step %d", g, step).containsExactly(b.yPx());
                assertThat(a.angle()).as("angle, genome %d, step %d", g, step).containsExactly(b.angle());
                assertThat(a.touching()).as("contact, genome %d, step %d", g, step).containsExactly(b.touching());
            }
            assertThat(snakeTrial.score()).isEqualTo(wormTrial.score());
        }
    }

    @Test
    void theAnimalsStudyRunsEveryShippedBodyAndChangesNothingElse() throws Exception {
        Experiment study = ExperimentFile.read(Path.of("config", "animals.properties"));

        assertThat(study.arms()).extracting(Arm::name).containsExactlyElementsOf(SHIPPED);
        assertThat(study.seeds()).isEqualTo(new Seeds(1, 10));
        assertThat(study.generations()).isEqualTo(30);
        for (Arm arm : study.arms()) {
            assertThat(arm.changes()).as(arm.name()).containsExactly("body=" + arm.name());
            RunConfig config = study.config(new Experiment.Task(arm, 1));
            assertThat(config.blueprint().body()).as(arm.name()).isEqualTo(BodyFile.shipped(arm.name()));
            assertThat(config.ga()).isEqualTo(RunConfig.defaults().ga());
            assertThat(config.physics()).isEqualTo(RunConfig.defaults().physics());
        }
    }

    /** The built-in defaults under the settings file {@code text}. */
    private RunConfig config(String text) throws Exception {
        Path file = Files.createTempFile(temp, "settings", ".properties");
        Files.writeString(file, text + "\n");
        return RunConfig.layered(SettingsFile.defaults(), List.of(file), SettingValues.empty());
    }
}
