package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.IntStream;
import java.util.stream.Stream;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.Pose;

/**
 * A summary of how a body moved, from its pose at every step, to name its gait: the gaits the
 * original report describes, <em>rolling</em> (the body turns over and over) and
 * <em>hop-rolling</em> (rolling with jumps, the whole body in the air for part of the time),
 * <em>leaping</em> (a body without feet taking off whole again and again, each flight some
 * height), crawling and twitching, the peristaltic crawl of joints that change length, and for a body
 * with {@link #feet} <em>walking</em> (the feet step in turn, the torso up) and
 * <em>hopping</em> (the whole body leaves the ground again and again).
 *
 * <p>Turns are the net rotation of the {@linkplain #turningPart turning part} (a worm's middle
 * segment, n / 2 of n; a legged body's torso), in whole revolutions (positive is
 * clockwise on screen, which rolls the body to the right). A part is off the ground in a step
 * when its lowest corner is more than {@link #CLEARANCE_PX} above it; the body is airborne when
 * every part is; a jump's height is then the lowest corner's clearance. The airborne share and
 * the highest jump are kept for the whole life and once more for the life after the first
 * {@link #SETTLING_STEPS} observed steps, which leaves out the start's drop (the worm starts
 * 15 px above the ground); the feet, the torso and the take-offs are counted after it only.
 * What it takes from each step is declared once per measure ({@link GaitMeasure}: what, over which
 * steps, in what unit) and the gaits are rules over those measures ({@link GaitRule}), tried in
 * order; behaviour descriptors read the same measures. Not thread-safe: feed it from one thread.
 *
 * @see #observe(Pose)
 */
public final class Gait {
    /**
     * How high above the ground a corner must be to count as off it, in original pixels: the 2009 program's
     * own measure. Model 2's boxes rest on the ground as the original's did; model 1's skin holds them just
     * under a pixel above it, still well below this (docs/model.md, "The skin").
     */
    public static final double CLEARANCE_PX = 2.0;
    /**
     * A gap bent further than this (part B's angle relative to part A, either way) is folded: near
     * flat, the two parts lying on each other, as the 2009 program's worms fold to curl up and roll. A
     * bend of π is folded flat.
     */
    public static final double FOLDED_BEND = 2.6;
    /** Turns needed to call a gait rolling. */
    public static final double ROLLING_TURNS = 1.0;
    /**
     * How high a jump after the start must lift the whole body to call a rolling gait hop-rolling: the
     * worm's own thickness, one segment height, in original pixels. Measured in the 2009 program
     * (docs/results.md, "The gaits"): its rollers never lift 20 px, but some rise more than their own
     * thickness after the start (13 and 19 px) while others stay within 7 px.
     */
    public static final double HOP_HEIGHT_PX = BodyDefinition.SEGMENT_HEIGHT_PX;
    /** The start left out of the settled figures: the drop onto the ground is over well before. */
    public static final int SETTLING_STEPS = 300;
    /**
     * How far the original worm must travel, if it does not roll, to call it crawling: its length, in
     * original pixels. Other bodies use their own length.
     */
    public static final double CRAWLING_DISTANCE_PX = BodyDefinition.WORM.lengthPx();
    /**
     * How far the gaps' lengths must swing (the median over the gaps of each one's 10th to 90th percentile,
     * after the start) for a crawl to be peristaltic, px. Set from the worms of
     * config/effectors-pilot.properties (docs/results.md, "The gaits").
     */
    public static final double PERISTALTIC_SWING_PX = 4.0;
    /**
     * Share of the settled steps in which the tracked part (a legged body's torso) must be off the ground,
     * its lowest corner more than {@link #CLEARANCE_PX} above it, for a walk: the torso stays up. Set from
     * the pilot (docs/results.md, "The legged gaits' thresholds").
     */
    public static final double TORSO_UP_SHARE = 0.8;
    /**
     * A foot steps when it spends at least this share of the settled steps on the ground (within {@link
     * #CLEARANCE_PX} of it) and at least as much off it, and lifts off at least {@link #REPEATEDLY} times:
     * not planted nor held up all the time. Set from the pilot (docs/results.md, "The legged gaits'
     * thresholds").
     */
    public static final double FOOT_SHARE = 0.05;
    /** A walk needs this many stepping feet: feet that alternate need two. */
    public static final int STEPPING_FEET = 2;
    /**
     * Share of the settled steps with some stepping foot on the ground and another off it for a walk: the
     * feet alternate, not all in phase. Set from the pilot (docs/results.md, "The legged gaits'
     * thresholds").
     */
    public static final double ALTERNATING_SHARE = 0.2;
    /**
     * Share of the settled steps with the whole body in the air for a hopping gait. Set from the pilot
     * (docs/results.md, "The legged gaits' thresholds").
     */
    public static final double HOPPING_AIRBORNE_SHARE = 0.05;
    /**
     * "Again and again": how many take-offs after the start (the whole body in the air after a step with a
     * part on the ground) make hopping, and how many lift-offs a stepping foot needs.
     */
    public static final int REPEATEDLY = 5;
    /**
     * How high a flight must lift the lowest part's centre above the ground ({@link Task#clearancePx}, model 2's
     * jump measure) to count as a leap, px. Set from a pilot of jump worms the study does not use
     * (seeds 101-110, 50 generations).
     */
    public static final double LEAP_HEIGHT_PX = 20;
    /** Leaps after the start that make a body without feet a leaper. Set from the same pilot. */
    public static final int LEAPS = 1;
    /**
     * Every gait's name, in the order reports count them; a broken simulation is {@link Motion#FAILED}.
     * Only a body with feet ({@link #feet}) can walk or hop. The rules' order ({@link GaitRule}).
     */
    public static final List<String> NAMES = Stream.concat(Arrays.stream(GaitRule.values()).map(GaitRule::gait),
            Stream.of(Motion.FAILED)).toList();

    private final BodyDefinition body;
    private final boolean lengthsChange;
    private final int[] feet;
    /** The ground clearances are measured against: the highest ground under each part. */
    private final Terrain ground;
    /** Each measure's tally, by {@link GaitMeasure#ordinal()}; those that take every step, and those that take the settled ones. */
    private final GaitTallies.Tally[] tallies = new GaitTallies.Tally[GaitMeasure.values().length];
    private final List<GaitTallies.Tally> lifeTallies = new ArrayList<>();
    private final List<GaitTallies.Tally> settledTallies = new ArrayList<>();

    private int steps;
    private boolean wasAirborne;

    /** A summary for the original's worm. */
    public Gait() {
        this(BodyDefinition.WORM);
    }

    /** A summary for {@code body} whose joints only bend. */
    public Gait(BodyDefinition body) {
        this(body, body, false, Terrain.FLAT);
    }

    /**
     * A summary for {@code body} whose joints are {@code joint}'s where the body gives them no
     * drive of their own: only joints that {@link JointKind#changesLength() change length} can
     * make a peristaltic gait, since the gaps of the others change length only as they bend, a
     * wave of bending and not of length.
     */
    public Gait(BodyDefinition body, JointKind joint) {
        this(body, body, lengthsChange(body, joint), Terrain.FLAT);
    }

    /**
     * A summary for {@code body}, an individual's own body grown from {@code start} (a run that
     * evolves bodies): which parts are feet, and which part's turns make a roll, are the
     * starting body's, so that every individual of a run is named by the same parts.
     */
    public Gait(BodyDefinition body, BodyDefinition start, JointKind joint) {
        this(body, start, lengthsChange(body, joint), Terrain.FLAT);
    }

    /** As {@link #Gait(BodyDefinition, BodyDefinition, JointKind)}, on {@code ground}: airborne, jumps and contact against the ground under each part. */
    public Gait(BodyDefinition body, BodyDefinition start, JointKind joint, Terrain ground) {
        this(body, start, lengthsChange(body, joint), ground);
    }

    private Gait(BodyDefinition body, BodyDefinition start, boolean lengthsChange, Terrain ground) {
        this.body = body;
        this.lengthsChange = lengthsChange;
        this.feet = feet(start);
        this.ground = ground;
        GaitMeasure.Of parts = new GaitMeasure.Of(body, feet, GaitMeasure.turningPart(start), ground);
        for (GaitMeasure measure : GaitMeasure.values()) {
            GaitTallies.Tally tally = measure.tally(parts);
            tallies[measure.ordinal()] = tally;
            if (!measure.leggedOnly() || feet.length > 0) {
                (measure.window() == GaitMeasure.Window.LIFE ? lifeTallies : settledTallies).add(tally);
            }
        }
    }

    /**
     * The parts of {@code body} that are feet: the leaves of its joint tree (parts with one
     * joint) other than the tracked part whose centre lies lower at the start than the tracked
     * part's: the ends of limbs that hang from the torso. A worm, lying flat, has none, and
     * neither has any chain tracked at one end; a head above the torso is no foot.
     */
    public static int[] feet(BodyDefinition body) {
        int[] joints = new int[body.partCount()];
        for (BodyDefinition.Joint joint : body.joints()) {
            joints[joint.partA()]++;
            joints[joint.partB()]++;
        }
        double torsoY = body.part(body.tracked()).yPx();
        return IntStream.range(0, body.partCount())
                .filter(i -> i != body.tracked() && joints[i] == 1 && body.part(i).yPx() > torsoY).toArray();
    }

    /** Whether {@code body} has {@link #feet}, and so can walk or hop. */
    public static boolean legged(BodyDefinition body) {
        return feet(body).length > 0;
    }

    /** The gaits a body can have: {@link #NAMES}, less walking and hopping unless it is {@link #legged}. */
    public static List<String> names(boolean legged) {
        if (legged) {
            return NAMES;
        }
        return Stream.concat(Arrays.stream(GaitRule.values()).filter(rule -> !rule.leggedOnly()).map(GaitRule::gait),
                Stream.of(Motion.FAILED)).toList();
    }

    private static boolean lengthsChange(BodyDefinition body, JointKind joint) {
        for (int j = 0; j < body.jointCount(); j++) {
            if (body.driveOf(j, joint).changesLength()) {
                return true;
            }
        }
        return false;
    }

    /** Takes the pose after one more step. */
    public void observe(Pose pose) {
        double[] clearances = new double[pose.parts()];
        double lowest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pose.parts(); i++) {
            clearances[i] = GaitStep.clearancePx(body, ground, i, pose);
            lowest = Math.min(lowest, clearances[i]);
        }
        int feetOn = 0;
        for (int f = 0; f < feet.length; f++) {
            feetOn |= clearances[feet[f]] <= CLEARANCE_PX ? 1 << f : 0;
        }
        GaitStep step = new GaitStep(pose, clearances, lowest, GaitStep.bends(body, pose), feetOn, wasAirborne);
        steps++;
        for (GaitTallies.Tally tally : lifeTallies) {
            tally.add(step);
        }
        if (steps > SETTLING_STEPS) {
            for (GaitTallies.Tally tally : settledTallies) {
                tally.add(step);
            }
        }
        wasAirborne = step.airborne();
    }

    /** {@code measure}'s values so far: one, or one per foot ({@link GaitMeasure#perFoot}); 0 for a measure the body lacks. */
    public double[] values(GaitMeasure measure) {
        return tallies[measure.ordinal()].values(this);
    }

    /** {@code measure}'s value so far; for a {@linkplain GaitMeasure#perFoot per-foot} measure, its first foot's (0 without feet). */
    public double value(GaitMeasure measure) {
        double[] values = values(measure);
        return values.length == 0 ? 0 : values[0];
    }

    /** The body observed. */
    BodyDefinition body() {
        return body;
    }

    /** Whether its joints change length, so that it can crawl peristaltically. */
    boolean lengthsChange() {
        return lengthsChange;
    }

    /** Whether it turned over at least {@link #ROLLING_TURNS} times, either way. */
    boolean rolls() {
        return !(Math.abs(turns()) < ROLLING_TURNS);
    }

    /** Net revolutions of the {@linkplain #turningPart turning part} so far. */
    public double turns() {
        return value(GaitMeasure.TURNS);
    }

    /** Share of observed steps with the whole body off the ground. */
    public double airborneShare() {
        return value(GaitMeasure.AIRBORNE_SHARE);
    }

    /** The largest gap between the body and the ground, in original pixels. */
    public double highestJumpPx() {
        return value(GaitMeasure.HIGHEST_JUMP);
    }

    /** Share of the steps after the first {@link #SETTLING_STEPS} with the whole body off the ground. */
    public double settledAirborneShare() {
        return value(GaitMeasure.SETTLED_AIRBORNE_SHARE);
    }

    /** The largest gap between the body and the ground after the first {@link #SETTLING_STEPS} steps, px. */
    public double settledHighestJumpPx() {
        return value(GaitMeasure.SETTLED_HIGHEST_JUMP);
    }

    /** The largest bend of any gap after the first {@link #SETTLING_STEPS} steps, rad in [0, π]. */
    public double settledLargestBend() {
        return value(GaitMeasure.LARGEST_BEND);
    }

    /** Share of joint-steps after the first {@link #SETTLING_STEPS} steps bent past {@link #FOLDED_BEND}. */
    public double settledFoldedShare() {
        return value(GaitMeasure.FOLDED_SHARE);
    }

    /** The median over the gaps of how far each gap's length swung after the start, px (see {@link LengthWaves}). */
    public double settledLengthSwingPx() {
        return value(GaitMeasure.GAP_SWING);
    }

    private LengthWaves waves() {
        return ((GaitTallies.Waves) tallies[GaitMeasure.GAP_SWING.ordinal()]).waves;
    }

    /**
     * Whether after the start one wave of length ran the whole body: the delay from each gap's
     * swings to the next gap's at least one step, the same way for every pair (see {@link LengthWaves}).
     */
    public boolean lengthWaveTravels() {
        return waves().travels();
    }

    /** The delays from each gap's swings to the next gap's, steps: positive runs tail to head. */
    public int[] lengthWaveLags() {
        return waves().lags();
    }

    /** Whether the body has {@link #feet}. */
    public boolean legged() {
        return feet.length > 0;
    }

    /** Share of the settled steps with the tracked part (the torso) off the ground; 0 without feet. */
    public double settledTorsoUpShare() {
        return value(GaitMeasure.TORSO_UP_SHARE);
    }

    /** For each foot, the share of the settled steps it spent on the ground (within {@link #CLEARANCE_PX}). */
    public double[] settledFootOnShares() {
        return values(GaitMeasure.FOOT_ON_SHARE);
    }

    /** For each foot, how often it left the ground after the start. */
    public int[] settledFootLiftOffs() {
        double[] counts = values(GaitMeasure.FOOT_LIFT_OFFS);
        int[] liftOffs = new int[counts.length];
        for (int f = 0; f < counts.length; f++) {
            liftOffs[f] = (int) counts[f];
        }
        return liftOffs;
    }

    /** Which feet step: on the ground and off it each {@link #FOOT_SHARE} of the settled steps, lifting off {@link #REPEATEDLY}. */
    public boolean[] steppingFeet() {
        double[] on = settledFootOnShares();
        int[] liftOffs = settledFootLiftOffs();
        boolean[] stepping = new boolean[feet.length];
        for (int f = 0; f < feet.length; f++) {
            stepping[f] = on[f] >= FOOT_SHARE && 1 - on[f] >= FOOT_SHARE && liftOffs[f] >= REPEATEDLY;
        }
        return stepping;
    }

    /** Share of the settled steps with some stepping foot on the ground and another off it; 0 with fewer than two. */
    public double settledAlternatingShare() {
        return value(GaitMeasure.ALTERNATING_SHARE);
    }

    /** How often the whole body left the ground after the start; counted for legged bodies only. */
    public int settledTakeOffs() {
        return (int) value(GaitMeasure.TAKE_OFFS);
    }

    /** How often after the start a flight lifted the lowest part centre {@link #LEAP_HEIGHT_PX}. */
    public int settledLeaps() {
        return (int) value(GaitMeasure.LEAPS);
    }

    /** How far the body's centre moved to the right, in original pixels. */
    public double distancePx() {
        return value(GaitMeasure.DISTANCE);
    }

    /** The gait of the first {@link GaitRule} that holds for the measures so far. */
    public String name() {
        return GaitRule.name(this);
    }

    @Override
    public String toString() {
        String text = String.format(java.util.Locale.ROOT, "%s (%.1f turns, airborne %.0f%% of the time, highest jump "
                        + "%.0f px after step %d", name(), turns(), 100 * settledAirborneShare(), settledHighestJumpPx(),
                SETTLING_STEPS);
        if (lengthsChange) {
            StringBuilder lags = new StringBuilder();
            for (int lag : lengthWaveLags()) {
                lags.append(lags.length() == 0 ? "" : " ").append(lag);
            }
            text += String.format(java.util.Locale.ROOT, "; gaps swing %.1f px, wave lags %s steps",
                    settledLengthSwingPx(), lags.length() == 0 ? "none" : lags);
        }
        if (feet.length > 0) {
            StringBuilder onShares = new StringBuilder();
            for (double on : settledFootOnShares()) {
                onShares.append(onShares.length() == 0 ? "" : " ").append(String.format(java.util.Locale.ROOT, "%.0f%%",
                        100 * on));
            }
            StringBuilder liftOffs = new StringBuilder();
            for (int lifts : settledFootLiftOffs()) {
                liftOffs.append(liftOffs.length() == 0 ? "" : " ").append(lifts);
            }
            text += String.format(java.util.Locale.ROOT, "; torso up %.0f%%, feet down %s, lift-offs %s, stepping feet "
                            + "alternate %.0f%%, %d take-offs", 100 * settledTorsoUpShare(), onShares, liftOffs,
                    100 * settledAlternatingShare(), settledTakeOffs());
        }
        return text + ")";
    }
}
