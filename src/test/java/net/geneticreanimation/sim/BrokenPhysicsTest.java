package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Muscle;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Servo;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Genomes and settings chosen to provoke the physics: saturated and alternating weights, and
 * the corners of every allowed setting range. Within the ranges nothing may break (that is
 * what the ranges promise); outside them the settings are refused before anything runs.
 */
class BrokenPhysicsTest {
    private static final PhysicsSettings DEFAULTS = RunConfig.defaults().physics();

    /** Weights at the edge of the range, in the patterns that drive the joints hardest. */
    static List<Genome> extremeGenomes() {
        List<Genome> genomes = new ArrayList<>();
        genomes.add(pattern(i -> 1));
        genomes.add(pattern(i -> -1));
        genomes.add(pattern(i -> i % 2 == 0 ? 1 : -1));
        genomes.add(pattern(i -> i % 2 == 0 ? -1 : 1));
        genomes.add(pattern(i -> (i / BodyDefinition.WORM.partCount()) % 2 == 0 ? 1 : -1));
        genomes.add(pattern(i -> i / BodyDefinition.WORM.partCount() == i % BodyDefinition.WORM.partCount() ? 1 : -1));
        return genomes;
    }

    private static Genome pattern(java.util.function.IntToDoubleFunction gene) {
        double[] genes = new double[Blueprint.ORIGINAL.genomeLength()];
        Arrays.setAll(genes, gene::applyAsDouble);
        return new Genome(genes);
    }

    private static PhysicsSettings physics(double metresPerPixel, double timeStep, int iterations, double gravity,
                                           double friction, double gain, double torque) {
        return DEFAULTS.toBuilder().metresPerPixel(metresPerPixel).timeStep(timeStep).iterations(iterations)
                .gravity(gravity).friction(friction).joint(JointKind.SERVO).drive(Servo.GAIN, gain)
                .drive(Servo.MAX_TORQUE, torque).build();
    }

    /**
     * The corners measured to be the hardest (docs/reliability.md): strongest servo with the
     * smallest and largest scale and time step, strongest gravity, fewest iterations.
     */
    static Stream<Arguments> hardCorners() {
        double maxTorque = Servo.MAX_TORQUE.max();
        double minScale = PhysicsSettings.MIN_METRES_PER_PIXEL;
        double maxScale = PhysicsSettings.MAX_METRES_PER_PIXEL;
        double shortStep = PhysicsSettings.MIN_TIME_STEP;
        double longStep = PhysicsSettings.MAX_TIME_STEP;
        return Stream.of(
                Arguments.of("defaults", DEFAULTS),
                Arguments.of("strongest servo, smallest scale, longest step, strong gravity, 1 iteration",
                        physics(minScale, longStep, 1, 1000, 0.2, 1000, maxTorque)),
                Arguments.of("strongest servo, smallest scale, default step, strong gravity, 1 iteration",
                        physics(minScale, DEFAULTS.timeStep(), 1, 1000, 0.2, 1000, maxTorque)),
                Arguments.of("strongest servo, smallest scale, longest step, no gravity, no friction",
                        physics(minScale, longStep, 20, 0, 0, 1000, maxTorque)),
                Arguments.of("strongest servo, smallest scale, longest step, no gravity, most friction",
                        physics(minScale, longStep, 1, 0, 10, 1000, maxTorque)),
                Arguments.of("strongest servo, largest scale, longest step, strong gravity",
                        physics(maxScale, longStep, 1, 1000, 10, 1000, maxTorque)),
                Arguments.of("strongest servo, shortest step",
                        physics(minScale, shortStep, 1, 1000, 0.2, 1000, maxTorque)),
                Arguments.of("weakest servo, longest step",
                        physics(maxScale, longStep, 1, 1000, 10, 0.01, 0.01)),
                Arguments.of("continuous collision with the strongest servo",
                        physics(minScale, longStep, 20, 1000, 0.2, 1000, maxTorque).withContinuousCollision(true)));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("hardCorners")
    void extremeGenomesAtTheCornersOfTheAllowedRangesLiveTheirWholeLife(String name, PhysicsSettings physics) {
        for (Genome genome : extremeGenomes()) {
            Trial trial = new Trial(genome, physics, Blueprint.ORIGINAL.forJoint(physics.joint()));
            assertThat(trial.advance(2000)).as(name).isEqualTo(2000);
            assertThat(trial.failed()).as(name).isFalse();
            assertThat(Double.isFinite(trial.score().fitness())).isTrue();
            assertFinite(trial.pose());
        }
    }

    private static void assertFinite(Pose pose) {
        for (int i = 0; i < BodyDefinition.WORM.partCount(); i++) {
            assertThat(Double.isFinite(pose.x(i)) && Double.isFinite(pose.y(i)) && Double.isFinite(pose.angle(i)))
                    .as("segment " + i + " of the pose").isTrue();
        }
    }

    @Test
    void aLifeOfOneStepIsScored() {
        for (Genome genome : extremeGenomes()) {
            Score score = Trial.evaluate(genome, DEFAULTS, Blueprint.ORIGINAL, 1);
            assertThat(score.failed()).isFalse();
            assertThat(Double.isFinite(score.fitness())).isTrue();
        }
    }

    @Test
    void anEvolutionAtTheHardestCornerWritesNoNonFiniteNumber(@TempDir Path temp) throws Exception {
        PhysicsSettings physics = (PhysicsSettings) hardCorners().skip(1).findFirst().orElseThrow().get()[1];
        for (int lifespan : new int[] {1, 300}) {
            RunConfig config = new RunConfig(4, 3, lifespan, GaSettings.builder().populationSize(6).mutationRate(0.5).build(), physics,
                    Blueprint.ORIGINAL.forJoint(physics.joint()));
            Path folder = temp.resolve("life-" + lifespan);
            new EvolutionRun(RunStart.fresh(config, RunFolder.create(folder, config, "test")), 2).evolve(
                    new EvolutionRun.Observer() {
                    });
            try (Stream<Path> files = Files.list(folder)) {
                for (Path file : files.toList()) {
                    assertThat(Files.readString(file)).as(file.toString())
                            .doesNotContain("NaN").doesNotContain("Infinity");
                }
            }
            assertThat(Files.readAllLines(folder.resolve(RunFolder.STATS))).hasSize(5);
        }
    }

    @ParameterizedTest(name = "{0}={1} is refused")
    @MethodSource("unstableSettings")
    void settingsOutsideTheStableRangeAreRefusedUpFront(Setting<?> setting, String value, String problem) {
        var values = SettingsFile.defaults().with(setting, value, "test.properties:3");
        assertThatThrownBy(() -> RunConfig.from(values))
                .isInstanceOf(InvalidSettingException.class)
                .hasMessage("test.properties:3: " + setting.key() + " " + problem);
    }

    static Stream<Arguments> unstableSettings() {
        return Stream.of(
                Arguments.of(Setting.METRES_PER_PIXEL, "0.001", "must be in [0.01, 0.5], was 0.001"),
                Arguments.of(Setting.METRES_PER_PIXEL, "1", "must be in [0.01, 0.5], was 1.0"),
                Arguments.of(Setting.of(Servo.MAX_TORQUE), "100000", "must be in [0.01, 10000.0], was 100000.0"),
                Arguments.of(Setting.TIME_STEP, "0.1", "must be in [0.001, 0.06666666666666667], was 0.1"),
                Arguments.of(Setting.TIME_STEP, "0.0001", "must be in [0.001, 0.06666666666666667], was 1.0E-4"),
                Arguments.of(Setting.of(Servo.GAIN), "1e9", "must be in [0.01, 1000.0], was 1.0E9"),
                Arguments.of(Setting.GRAVITY, "-10", "must be in [0.0, 1000.0], was -10.0"),
                Arguments.of(Setting.VELOCITY_ITERATIONS, "0", "must be in 1..200, was 0"),
                Arguments.of(Setting.LIFESPAN, "0", "must be in 1..10000000, was 0"));
    }

    @Test
    void theStableRangesAdmitTheDefaults() {
        assertThat(DEFAULTS.metresPerPixel()).isBetween(PhysicsSettings.MIN_METRES_PER_PIXEL,
                PhysicsSettings.MAX_METRES_PER_PIXEL);
        assertThat(DEFAULTS.drives().get(Servo.MAX_TORQUE)).isLessThanOrEqualTo(Servo.MAX_TORQUE.max());
    }

    @Test
    void aSoundWormOfALongLifeWithoutGravityTravelsPastTheStartBoundWithoutBeingScoredBroken() {
        // The settings of a hostile test's finding: a worm that drifts steadily, with finite values throughout.
        PhysicsSettings drifting = physics(0.01, 0.0666, 1, 0, 0, 1000, 10000);
        java.util.SplittableRandom random = new java.util.SplittableRandom(1);
        Genome.random(Blueprint.ORIGINAL.genomeLength(), random);
        Genome genome = Genome.random(Blueprint.ORIGINAL.genomeLength(), random);
        Trial trial = new Trial(genome, drifting, Blueprint.ORIGINAL.forJoint(drifting.joint()));
        double farthest = 0;
        while (trial.steps() < 20_000 && trial.advance(1) == 1) {
            Pose pose = trial.pose();
            for (int i = 0; i < pose.parts(); i++) {
                farthest = Math.max(farthest, Math.max(Math.abs(pose.x(i)), Math.abs(pose.y(i))));
            }
        }
        assertThat(farthest).as("beyond the bound a body may reach at the start").isGreaterThan(Trial.SANE_BOUND_PX);
        assertThat(trial.failed()).isFalse();
        assertThat(trial.steps()).isEqualTo(20_000);
        assertThat(farthest).isLessThan(Trial.boundPx(drifting, 20_000));
    }

    @Test
    void theBoundGrowsOnlyAsFastAsTheSpeedBoundAllows() {
        assertThat(Trial.boundPx(DEFAULTS, 0)).isEqualTo(Trial.SANE_BOUND_PX);
        double perStep = 2 * Trial.SANE_SPEED_PX_PER_S * DEFAULTS.timeStep();
        assertThat(Trial.boundPx(DEFAULTS, 1000) - Trial.boundPx(DEFAULTS, 999)).isCloseTo(perStep,
                org.assertj.core.data.Offset.offset(1e-6));
    }

    /**
     * Found by the stability sweep over bodies: a 12-segment snake with the strongest muscles
     * at the smallest scale, the longest step, one iteration and the strongest gravity. Its
     * ropes go slack below jbox2d's linear slop, and jbox2d's rope joint leaks two pooled
     * rotations each time: after 50, jbox2d's own pool threw ArrayIndexOutOfBoundsException
     * in the middle of the life. With the world's pool balanced after every step it lives its
     * whole life and is scored.
     */
    @Test
    void aSnakeWhoseMuscleRopesGoSlackLivesItsWholeLife() {
        Blueprint snake = Blueprint.builder().body(BodyFile.shipped("snake-12").withEveryDrive(JointKind.MUSCLE))
                .joint(JointKind.MUSCLE).build();
        PhysicsSettings corner = DEFAULTS.toBuilder().metresPerPixel(PhysicsSettings.MIN_METRES_PER_PIXEL)
                .timeStep(PhysicsSettings.MAX_TIME_STEP).iterations(1).gravity(1000).friction(0)
                .joint(JointKind.MUSCLE).drive(Muscle.STRENGTH, Muscle.STRENGTH.max()).restitution(1).build()
                .withSetae(Setae.MAX_RATIO);
        double[] genes = new double[snake.genomeLength()];
        Arrays.fill(genes, -1);

        Trial trial = new Trial(new Genome(genes), corner, snake);
        assertThat(trial.advance(4000)).isEqualTo(4000);
        assertThat(trial.score().failed()).isFalse();
    }
}
