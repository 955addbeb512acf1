package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Pose;
import org.junit.jupiter.api.Test;

/**
 * The legged gaits from synthetic trajectories of a quadruped whose every part is placed by
 * hand: feet stepping in turn under a torso held up while it travels is walking; all feet down
 * together while it travels is crawling; the whole body in the air again and again is hopping;
 * the torso turning over is rolling; no travel is twitching. A worm has no feet and keeps its
 * gaits.
 */
class LeggedGaitTest {
    private static final int STEPS = 2000;
    /** A stride's period, steps. */
    private static final int PERIOD = 60;
    /** How far a lifted foot rises, px: well clear of {@link Gait#CLEARANCE_PX}. */
    private static final double LIFT_PX = 5;
    /** How far the body moves forward each step, px: 200 px in a life, twice the torso's length. */
    private static final double SPEED = 0.1;

    /** The quadruped of config/bodies: a 100 x 10 torso at y 120 and four legs of two 6 x 18 parts. */
    private static final BodyDefinition QUADRUPED = quadruped();

    private static BodyDefinition quadruped() {
        List<BodyDefinition.Part> parts = new ArrayList<>();
        List<BodyDefinition.Joint> joints = new ArrayList<>();
        parts.add(new BodyDefinition.Part("torso", 100, 10, -290, 120, 0, 1));
        double[] legX = {-330, -305, -275, -250};
        for (int leg = 0; leg < 4; leg++) {
            parts.add(new BodyDefinition.Part("thigh-" + leg, 6, 18, legX[leg], 144, 0, 1));
            parts.add(new BodyDefinition.Part("shin-" + leg, 6, 18, legX[leg], 172, 0, 1));
            joints.add(new BodyDefinition.Joint("hip-" + leg, 0, 1 + 2 * leg, legX[leg], 130, Optional.empty(),
                    Optional.empty()));
            joints.add(new BodyDefinition.Joint("knee-" + leg, 1 + 2 * leg, 2 + 2 * leg, legX[leg], 158,
                    Optional.empty(), Optional.empty()));
        }
        return new BodyDefinition("quadruped", parts, joints, 0);
    }

    /**
     * The quadruped at rest standing on the ground (its shins' feet on the ground's top), moved
     * {@code dx} forward and {@code up} px up, each leg lifted by {@code lift[leg]} px more and
     * the torso turned by {@code torsoAngle}.
     */
    private static Pose pose(double dx, double up, double[] lift, double torsoAngle) {
        int n = QUADRUPED.partCount();
        double[] x = new double[n];
        double[] y = new double[n];
        double[] angle = new double[n];
        // The shins' lowest points are at 181 px at rest: 9 px down puts them on the ground.
        double drop = 9 - up;
        for (int i = 0; i < n; i++) {
            BodyDefinition.Part part = QUADRUPED.part(i);
            x[i] = part.xPx() + dx;
            y[i] = part.yPx() + drop - (i == 0 ? 0 : lift[(i - 1) / 2]);
        }
        angle[0] = torsoAngle;
        return new Pose(x, y, angle, new boolean[n]);
    }

    /** Lifts of the four legs at {@code step} when each is up for the half stride starting {@code phase[leg]} steps on. */
    private static double[] lifts(int step, int[] phase) {
        double[] lift = new double[4];
        for (int leg = 0; leg < 4; leg++) {
            lift[leg] = Math.floorMod(step + phase[leg], PERIOD) < PERIOD / 2 ? LIFT_PX : 0;
        }
        return lift;
    }

    private interface Trajectory {
        Pose at(int step);
    }

    private static Gait observe(Trajectory trajectory) {
        Gait gait = new Gait(QUADRUPED, JointKind.SERVO);
        for (int step = 0; step < STEPS; step++) {
            gait.observe(trajectory.at(step));
        }
        return gait;
    }

    /** Diagonal legs together, the two pairs half a stride apart: a trot without flight. */
    private static final int[] TROT = {0, PERIOD / 2, PERIOD / 2, 0};

    @Test
    void theQuadrupedsFeetAreItsShinsAndItsTorsoTurns() {
        assertThat(Gait.feet(QUADRUPED)).containsExactly(2, 4, 6, 8);
        assertThat(Gait.legged(QUADRUPED)).isTrue();
        assertThat(GaitMeasure.turningPart(QUADRUPED)).isZero();
    }

    @Test
    void feetSteppingInTurnUnderATorsoHeldUpWhileTravellingIsWalking() {
        Gait gait = observe(step -> pose(SPEED * step, 0, lifts(step, TROT), 0));

        assertThat(gait.distancePx()).isGreaterThan(QUADRUPED.lengthPx());
        assertThat(gait.settledTorsoUpShare()).isEqualTo(1.0);
        assertThat(gait.steppingFeet()).containsExactly(true, true, true, true);
        assertThat(gait.settledAlternatingShare()).isEqualTo(1.0);
        assertThat(gait.settledTakeOffs()).isZero();
        assertThat(gait.name()).isEqualTo("walking");
        assertThat(gait.toString()).contains("torso up 100%, feet down 49% 51% 51% 49%, lift-offs 28 28 28 28, stepping feet alternate 100%");
    }

    @Test
    void oneFootPlantedWhileTheOthersStepIsStillWalking() {
        Gait gait = observe(step -> {
            double[] lift = lifts(step, TROT);
            lift[1] = 0;
            return pose(SPEED * step, 0, lift, 0);
        });

        assertThat(gait.steppingFeet()).containsExactly(true, false, true, true);
        assertThat(gait.name()).isEqualTo("walking");
    }

    @Test
    void allFeetDownTogetherWhileTravellingIsCrawling() {
        Gait gait = observe(step -> pose(SPEED * step, 0, new double[4], 0));

        assertThat(gait.steppingFeet()).containsExactly(false, false, false, false);
        assertThat(gait.settledAlternatingShare()).isZero();
        assertThat(gait.name()).isEqualTo("crawling");
    }

    @Test
    void allFeetLiftedTogetherUnderATorsoHeldUpIsTheWholeBodyInTheAir() {
        Gait gait = observe(step -> pose(SPEED * step, 0, lifts(step, new int[4]), 0));

        assertThat(gait.settledAlternatingShare()).isZero();
        assertThat(gait.settledAirborneShare()).isGreaterThan(0.4);
        assertThat(gait.name()).isEqualTo("hopping");
    }

    @Test
    void feetSteppingInTurnWithTheBellyOnTheGroundIsCrawling() {
        // The torso lies on the ground while the feet step in turn: an animal dragging itself.
        Gait gait = observe(step -> {
            Pose standing = pose(SPEED * step, 0, lifts(step, TROT), 0);
            double[] y = standing.yPx();
            y[0] = 185;
            return new Pose(standing.xPx(), y, standing.angle(), standing.touching());
        });

        assertThat(gait.steppingFeet()).containsExactly(true, true, true, true);
        assertThat(gait.settledTorsoUpShare()).isZero();
        assertThat(gait.name()).isEqualTo("crawling");
    }

    @Test
    void theWholeBodyInTheAirAgainAndAgainWithoutTurningIsHopping() {
        // In the air 20 steps of every 60, 10 px up at the top of each hop.
        Gait gait = observe(step -> {
            int t = step % PERIOD;
            double up = t < 20 ? 10 * Math.sin(Math.PI * (t + 1) / 21) : 0;
            return pose(SPEED * step, up, new double[4], 0);
        });

        assertThat(gait.settledTakeOffs()).isGreaterThanOrEqualTo(Gait.REPEATEDLY);
        assertThat(gait.settledAirborneShare()).isGreaterThan(Gait.HOPPING_AIRBORNE_SHARE);
        assertThat(Math.abs(gait.turns())).isLessThan(Gait.ROLLING_TURNS);
        assertThat(gait.name()).isEqualTo("hopping");
    }

    @Test
    void oneHopIsNoHoppingGait() {
        Gait gait = observe(step -> pose(SPEED * step, step > 1000 && step < 1200 ? 10 : 0, lifts(step, TROT), 0));

        assertThat(gait.settledTakeOffs()).isEqualTo(1);
        assertThat(gait.name()).isEqualTo("walking");
    }

    @Test
    void theTorsoTurningOverIsRolling() {
        // Turning twice 20 px up in the air, then twice more standing in place.
        Gait gait = observe(step -> pose(SPEED * step, 20, new double[4], 2 * Math.PI * step / 1000.0));

        assertThat(gait.turns()).isGreaterThanOrEqualTo(Gait.ROLLING_TURNS);
        assertThat(gait.settledHighestJumpPx()).isGreaterThan(Gait.HOP_HEIGHT_PX);
        assertThat(gait.name()).isEqualTo("hop-rolling");
        Gait inPlace = observe(step -> pose(0, 0, new double[4], 2 * Math.PI * step / 1000.0));
        assertThat(inPlace.name()).isEqualTo("rolling");
    }

    @Test
    void steppingWithoutTravelIsTwitching() {
        assertThat(observe(step -> pose(0, 0, lifts(step, TROT), 0)).name()).isEqualTo("twitching");
    }

    @Test
    void aWormHasNoFeetTurnsByItsMiddleSegmentAndNeverWalksNorHops() {
        for (int segments = 2; segments <= BodyDefinition.MAX_SEGMENTS; segments++) {
            BodyDefinition worm = BodyDefinition.chain(segments);
            assertThat(Gait.feet(worm)).as("%d segments", segments).isEmpty();
            assertThat(GaitMeasure.turningPart(worm)).isEqualTo(segments / 2);
        }
        assertThat(Gait.names(false)).containsExactly("rolling", "hop-rolling", "leaping", "peristaltic", "crawling",
                "twitching", "failed");
        assertThat(Gait.names(true)).isEqualTo(Gait.NAMES);
        assertThat(Gait.NAMES).containsSubsequence(Gait.names(false)).contains("walking", "hopping");
        assertThat(new Gait().legged()).isFalse();
        assertThat(new Gait().toString()).doesNotContain("torso").doesNotContain("feet");
    }

    @Test
    void aSummaryCountsWalkingAndHoppingOnlyWhereABodyHasFeet() {
        Motion worm = new Motion(100, false, "crawling", 0, 0, 0, 0, 0, 0, 0, Optional.empty());
        Motion walker = new Motion(300, false, "walking", 0, 0, 0, 0, 0, 0, 0,
                Optional.of(new Motion.Legs(1, 4, 4, 1, 0)));

        assertThat(MotionSummary.of(List.of(worm)).gaitNames())
                .isEqualTo("rolling / hop-rolling / leaping / peristaltic / crawling / twitching / failed");
        MotionSummary legged = MotionSummary.of(List.of(worm, walker));
        assertThat(legged.gaitNames())
                .isEqualTo("rolling / hop-rolling / leaping / walking / hopping / peristaltic / crawling / twitching / failed");
        assertThat(legged.gaitCounts()).isEqualTo("0 / 0 / 0 / 1 / 0 / 0 / 1 / 0 / 0");
    }
}
