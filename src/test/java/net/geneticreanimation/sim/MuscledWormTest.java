package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Muscle;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Animal;
import net.geneticreanimation.evolution.Genome;
import org.jbox2d.common.Vec2;
import org.junit.jupiter.api.Test;

/** A muscled worm (joint=muscle) in a real arena: what contracting and relaxing do, and the limits that hold. The muscle on one gap: creature.MuscleTest. */
class MuscledWormTest {
    private static final PhysicsSettings PHYSICS = SimulationFixtures.PHYSICS.withJoint(JointKind.MUSCLE);
    private static final Blueprint MUSCLED = Blueprint.ORIGINAL.forJoint(JointKind.MUSCLE);
    /** Room for jbox2d's position slop (0.005 m, 0.25 px at the default scale) and a little more. */
    private static final double SLOP_PX = 0.5;
    /**
     * How deep two segments may press into each other, px: a seventh of a segment's 10 px. Where
     * a folded gap or a curled-up worm presses segments together against the joints, jbox2d's
     * contacts give a little (measured: up to 1.26 px, in the curl below); a segment passing
     * through another would be 10 px deep.
     */
    private static final double OVERLAP_BOUND_PX = 1.5;
    private static final double START_GAP_PX = 10;

    private static final int TOP = 0;
    private static final int BOTTOM = 1;

    /** A worm whose every gap's muscles are held at these rest lengths for {@code steps} steps. */
    private static Animal hold(double topPx, double bottomPx, int steps, Limits limits) {
        Arena arena = new Arena(PHYSICS);
        Animal worm = arena.addAnimal(MUSCLED);
        for (int step = 0; step < steps; step++) {
            for (int gap = 0; gap < worm.joints(); gap++) {
                worm.holdCommand(2 * gap + TOP, topPx);
                worm.holdCommand(2 * gap + BOTTOM, bottomPx);
            }
            arena.step();
            limits.record(worm, arena.settings().scale());
        }
        return worm;
    }

    /** The bend of gap i: segment i+1's angle less segment i's, in the original's sense (y down, clockwise positive). */
    private static double bend(Animal worm, int gap) {
        return worm.angle(gap + 1) - worm.angle(gap);
    }

    @Test
    void aWormStartsWithEveryMuscleAtItsRestLengthAndTwoOutputsPerGap() {
        Animal worm = new Arena(PHYSICS).addAnimal(MUSCLED);

        assertThat(MUSCLED.brain().outputs()).isEqualTo(8);
        assertThat(MUSCLED.brain().nodes()).isEqualTo(9);
        assertThat(MUSCLED.genomeLength()).isEqualTo(81);
        assertThat(worm.outputs()).isEqualTo(8);
        for (int k = 0; k < worm.outputs(); k++) {
            assertThat(worm.command(k)).isEqualTo(START_GAP_PX);
        }
        for (int gap = 0; gap < worm.joints(); gap++) {
            assertThat(worm.gapLengthPx(gap)).isCloseTo(START_GAP_PX, org.assertj.core.api.Assertions.within(1e-4));
        }
    }

    @Test
    void contractingBothMusclesShortensEveryGap() {
        Limits limits = new Limits();
        Animal worm = hold(Muscle.MIN_LENGTH_PX, Muscle.MIN_LENGTH_PX, 300, limits);

        for (int gap = 0; gap < worm.joints(); gap++) {
            assertThat(worm.gapLengthPx(gap)).as("gap " + gap).isLessThan(4);
            assertThat(Math.abs(bend(worm, gap))).as("gap " + gap).isLessThan(0.1);
        }
        limits.assertHeld();
    }

    @Test
    void relaxingBothMusclesLengthensEveryGapUpToTheLimitAndNeverPast() {
        Limits limits = new Limits();
        Animal worm = hold(Muscle.MAX_LENGTH_PX, Muscle.MAX_LENGTH_PX, 300, limits);

        for (int gap = 0; gap < worm.joints(); gap++) {
            assertThat(worm.gapLengthPx(gap)).as("gap " + gap).isGreaterThan(Muscle.MAX_LENGTH_PX - 1);
        }
        limits.assertHeld();
    }

    @Test
    void contractingTheTopMuscleCurlsTheWormUpAndTheBottomOneDown() {
        Limits limits = new Limits();
        Animal up = hold(Muscle.MIN_LENGTH_PX, Muscle.MAX_LENGTH_PX, 300, limits);
        Animal down = hold(Muscle.MAX_LENGTH_PX, Muscle.MIN_LENGTH_PX, 300, limits);

        // The top edges drawn together turn each segment clockwise against the one behind it in
        // jbox2d (y up): counter-clockwise, negative, in the original's angles (y down).
        for (int gap = 0; gap < up.joints(); gap++) {
            assertThat(bend(up, gap)).as("gap " + gap).isLessThan(-0.5);
            assertThat(bend(down, gap)).as("gap " + gap).isGreaterThan(0.5);
        }
        limits.assertHeld();
    }

    @Test
    void aWormHeldContractedAtTheSmallestScaleLivesAWholeLife() {
        // The smallest scale makes jbox2d's linear slop (0.005 m) half a pixel, the strongest
        // gravity presses the gaps shut: no rope may come that close to its own ends.
        for (double scale : new double[] {PhysicsSettings.MIN_METRES_PER_PIXEL, 0.02}) {
            PhysicsSettings physics = PHYSICS.toBuilder().metresPerPixel(scale).iterations(1)
                    .gravity(PhysicsSettings.MAX_GRAVITY).drive(Muscle.STRENGTH, Muscle.STRENGTH.max()).build();
            Arena arena = new Arena(physics);
            Animal worm = arena.addAnimal(MUSCLED);
            for (int step = 0; step < 4000; step++) {
                for (int k = 0; k < worm.outputs(); k++) {
                    worm.holdCommand(k, Muscle.MIN_LENGTH_PX);
                }
                arena.step();
            }
            assertThat(worm.isSound(Trial.boundPx(physics, 4000), Trial.SANE_SPEED_PX_PER_S)).isTrue();
        }
    }

    /**
     * Also the test of jbox2d's pooled objects: with the rope between the facing ends (or no
     * second rope), this life exhausts the world's pool of rotations within 1300 steps.
     */
    @Test
    void flailingMusclesNeverPassTheLimitsOrLetSegmentsOverlap() {
        SplittableRandom random = new SplittableRandom(23);
        Limits limits = new Limits();
        Arena arena = new Arena(PHYSICS.withSetae(10));
        Animal worm = arena.addAnimal(MUSCLED);
        double[] held = new double[worm.outputs()];
        for (int step = 0; step < 3000; step++) {
            if (step % 15 == 0) {
                for (int k = 0; k < held.length; k++) {
                    held[k] = random.nextBoolean() ? Muscle.MIN_LENGTH_PX : Muscle.MAX_LENGTH_PX;
                }
            }
            for (int k = 0; k < held.length; k++) {
                worm.holdCommand(k, held[k]);
            }
            arena.step();
            limits.record(worm, arena.settings().scale());
        }
        limits.assertHeld();
        assertThat(limits.shortest).isLessThan(5);
        assertThat(limits.longest).isGreaterThan(Muscle.MAX_LENGTH_PX - 1);
    }

    @Test
    void randomBrainsKeepTheLimitsToo() {
        SplittableRandom random = new SplittableRandom(7);
        Limits limits = new Limits();
        for (int i = 0; i < 10; i++) {
            Trial trial = new Trial(Genome.random(MUSCLED.genomeLength(), random), PHYSICS, MUSCLED);
            for (int step = 0; step < 1000 && !trial.failed(); step++) {
                trial.advance(1);
                limits.record((Animal) trial.body(), PHYSICS.scale());
            }
            assertThat(trial.failed()).isFalse();
        }
        limits.assertHeld();
    }

    /** The extremes seen over a life: gap lengths and the deepest overlap of any two segments. */
    private static final class Limits {
        double shortest = Double.POSITIVE_INFINITY;
        double longest = 0;
        double deepestOverlapPx = 0;

        void record(Animal worm, PixelScale scale) {
            for (int gap = 0; gap < worm.joints(); gap++) {
                shortest = Math.min(shortest, worm.gapLengthPx(gap));
                longest = Math.max(longest, worm.gapLengthPx(gap));
            }
            for (int i = 0; i < worm.parts(); i++) {
                for (int j = i + 1; j < worm.parts(); j++) {
                    deepestOverlapPx = Math.max(deepestOverlapPx, overlapPx(worm, i, j));
                }
            }
        }

        void assertHeld() {
            assertThat(longest).isLessThanOrEqualTo(Muscle.MAX_LENGTH_PX + SLOP_PX);
            assertThat(deepestOverlapPx).isLessThanOrEqualTo(OVERLAP_BOUND_PX);
        }
    }

    /** How deep segments i and j overlap, px (0 if apart): the least overlap over the boxes' four axes. */
    static double overlapPx(Animal worm, int i, int j) {
        double[][] a = corners(worm, i);
        double[][] b = corners(worm, j);
        double least = Double.POSITIVE_INFINITY;
        for (double[][] box : new double[][][] {a, b}) {
            for (int edge = 0; edge < 2; edge++) {
                double ax = box[edge + 1][0] - box[edge][0];
                double ay = box[edge + 1][1] - box[edge][1];
                double norm = Math.hypot(ax, ay);
                ax /= norm;
                ay /= norm;
                double overlap = Math.min(max(a, ax, ay), max(b, ax, ay)) - Math.max(min(a, ax, ay), min(b, ax, ay));
                least = Math.min(least, overlap);
            }
        }
        return Math.max(0, least);
    }

    /** Segment i's corners in original pixels, in order round the box. */
    private static double[][] corners(Animal worm, int i) {
        double halfW = BodyDefinition.SEGMENT_WIDTH_PX / 2;
        double halfH = BodyDefinition.SEGMENT_HEIGHT_PX / 2;
        double angle = worm.angle(i);
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        double[][] local = {{-halfW, -halfH}, {halfW, -halfH}, {halfW, halfH}, {-halfW, halfH}};
        double[][] world = new double[4][];
        for (int k = 0; k < 4; k++) {
            world[k] = new double[] {worm.xPx(i) + c * local[k][0] - s * local[k][1],
                    worm.yPx(i) + s * local[k][0] + c * local[k][1]};
        }
        return world;
    }

    private static double max(double[][] box, double ax, double ay) {
        double m = Double.NEGATIVE_INFINITY;
        for (double[] p : box) {
            m = Math.max(m, p[0] * ax + p[1] * ay);
        }
        return m;
    }

    private static double min(double[][] box, double ax, double ay) {
        double m = Double.POSITIVE_INFINITY;
        for (double[] p : box) {
            m = Math.min(m, p[0] * ax + p[1] * ay);
        }
        return m;
    }
}
