package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyPlan;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.PixelScale;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.Pose;

/**
 * A summary of how a body moved, from its pose at every step, to name its gait: the gaits the
 * original report describes, <em>rolling</em> (the body turns over and over) and
 * <em>hop-rolling</em> (rolling with jumps, the whole worm in the air for part of the time),
 * crawling and twitching, the peristaltic crawl of joints that change length, and for a body
 * with {@link #feet} <em>walking</em> (the feet step in turn, the torso up) and
 * <em>hopping</em> (the whole body leaves the ground again and again).
 *
 * <p>Turns are the net rotation of the {@linkplain #turningPart turning part} (a worm's middle
 * segment, n / 2 of n; a legged body's torso), in whole revolutions (positive is
 * clockwise on screen, which rolls the worm to the right). A part is off the ground in a step
 * when its lowest corner is more than {@link #CLEARANCE_PX} above it; the body is airborne when
 * every part is; a jump's height is then the lowest corner's clearance. The airborne share and
 * the highest jump are kept for the whole life and once more for the life after the first
 * {@link #SETTLING_STEPS} observed steps, which leaves out the start's drop (the worm starts
 * 15 px above the ground); the feet, the torso and the take-offs are counted after it only.
 * Not thread-safe: feed it from one thread.
 *
 * @see #observe(Pose)
 */
public final class Gait {
    /**
     * How high above the ground a corner must be to count as off it, in original pixels: the
     * 2009 program's own measure. Model 2's boxes rest on the ground as the original's did;
     * model 1's skin holds them just under a pixel above it, still well below this
     * (docs/model.md, "The skin").
     */
    public static final double CLEARANCE_PX = 2.0;
    /**
     * A gap bent further than this (segment i+1's angle relative to segment i, either way) is
     * folded: near flat, the two segments lying on each other, as the 2009 program's worms fold
     * to curl up and roll. A bend of π is folded flat.
     */
    public static final double FOLDED_BEND = 2.6;
    /** Turns needed to call a gait rolling. */
    public static final double ROLLING_TURNS = 1.0;
    /**
     * How high a jump after the start must lift the whole worm to call a rolling gait
     * hop-rolling: the worm's own thickness, one segment height, in original pixels. Measured in
     * the 2009 program (docs/results.md, "The gaits"): its rollers never lift 20 px, but some rise more
     * than their own thickness after the start (13 and 19 px) while others stay within 7 px.
     */
    public static final double HOP_HEIGHT_PX = BodyPlan.SEGMENT_HEIGHT_PX;
    /** The start left out of the settled figures: the drop onto the ground is over well before. */
    public static final int SETTLING_STEPS = 300;
    /**
     * How far the original worm must travel, if it does not roll, to call it crawling: its
     * length, in original pixels. Other bodies use their own length.
     */
    public static final double CRAWLING_DISTANCE_PX = BodyPlan.ORIGINAL.lengthPx();
    /**
     * How far the gaps' lengths must swing (the median over the gaps of each one's 10th to 90th
     * percentile, after the start) for a crawl to be peristaltic, px. Set from the worms of
     * config/effectors-pilot.properties (docs/results.md, "The gaits").
     */
    public static final double PERISTALTIC_SWING_PX = 4.0;
    /**
     * Share of the settled steps in which the tracked part (a legged body's torso) must be off
     * the ground, its lowest corner more than {@link #CLEARANCE_PX} above it, for a walk: the
     * torso stays up. Set from the pilot (docs/results.md, "The legged gaits' thresholds").
     */
    public static final double TORSO_UP_SHARE = 0.8;
    /**
     * A foot steps when it spends at least this share of the settled steps on the ground (within
     * {@link #CLEARANCE_PX} of it) and at least as much off it, and lifts off at least {@link
     * #REPEATEDLY} times: not planted nor held up all the time. Set from the pilot
     * (docs/results.md, "The legged gaits' thresholds").
     */
    public static final double FOOT_SHARE = 0.05;
    /** A walk needs this many stepping feet: feet that alternate need two. */
    public static final int STEPPING_FEET = 2;
    /**
     * Share of the settled steps with some stepping foot on the ground and another off it for a
     * walk: the feet alternate, not all in phase. Set from the pilot (docs/results.md, "The
     * legged gaits' thresholds").
     */
    public static final double ALTERNATING_SHARE = 0.2;
    /**
     * Share of the settled steps with the whole body in the air for a hopping gait. Set from the
     * pilot (docs/results.md, "The legged gaits' thresholds").
     */
    public static final double HOPPING_AIRBORNE_SHARE = 0.05;
    /**
     * "Again and again": how many take-offs after the start (the whole body in the air after a
     * step with a part on the ground) make hopping, and how many lift-offs a stepping foot needs.
     */
    public static final int REPEATEDLY = 5;
    /**
     * Every gait's name, in the order reports count them; a broken simulation is {@link
     * Motion#FAILED}. Only a body with feet ({@link #feet}) can walk or hop.
     */
    public static final List<String> NAMES = List.of("rolling", "hop-rolling", "walking", "hopping", "peristaltic",
            "crawling", "twitching", Motion.FAILED);
    /** The gaits only a body with feet has. */
    private static final List<String> LEGGED_ONLY = List.of("walking", "hopping");

    private final BodyDefinition body;
    private final boolean lengthsChange;
    private final LengthWaves waves;
    private final int[] feet;
    /** Each part's clearance above the ground in the step observed last, px ({@link #clearancePx}). */
    private final double[] clearances;
    private final int turningPart;

    private int steps;
    private int airborneSteps;
    private double firstAngle = Double.NaN;
    private double lastAngle;
    private double firstCentreX;
    private double lastCentreX;
    private double highestJumpPx;
    private int settledSteps;
    private int settledAirborneSteps;
    private double settledHighestJumpPx;
    private double settledLargestBend;
    private long settledJointSteps;
    private long settledFoldedJointSteps;
    private int settledTorsoUpSteps;
    private final int[] settledFootOnSteps;
    private final int[] settledFootLiftOffs;
    private final boolean[] footWasOn;
    /** Settled steps by which feet were on the ground: bit f of the index is foot f. */
    private final int[] settledStepsByFeetOn;
    private int settledTakeOffs;
    private boolean wasAirborne;
    /** The ground clearances are measured against: the highest ground under each part. */
    private Terrain ground = Terrain.FLAT;

    /** A summary for the original's worm. */
    public Gait() {
        this(BodyDefinition.WORM);
    }

    /** A summary for {@code body} whose joints only bend. */
    public Gait(BodyDefinition body) {
        this(body, false);
    }

    /**
     * A summary for {@code body} whose joints are {@code joint}'s where the body gives them no
     * drive of their own: only joints that {@link JointKind#changesLength() change length} can
     * make a peristaltic gait, since the gaps of the others change length only as they bend, a
     * wave of bending and not of length.
     */
    public Gait(BodyDefinition body, JointKind joint) {
        this(body, body, lengthsChange(body, joint));
    }

    /**
     * A summary for {@code body}, an individual's own body grown from {@code start} (a run that
     * evolves bodies): which parts are feet, and which part's turns make a roll, are the
     * starting body's, so that every individual of a run is named by the same parts.
     */
    public Gait(BodyDefinition body, BodyDefinition start, JointKind joint) {
        this(body, start, lengthsChange(body, joint));
    }

    /** As {@link #Gait(BodyDefinition, BodyDefinition, JointKind)}, on {@code ground}: airborne, jumps and contact against the ground under each part. */
    public Gait(BodyDefinition body, BodyDefinition start, JointKind joint, Terrain ground) {
        this(body, start, joint);
        this.ground = ground;
    }

    private Gait(BodyDefinition body, boolean lengthsChange) {
        this(body, body, lengthsChange);
    }

    private Gait(BodyDefinition body, BodyDefinition start, boolean lengthsChange) {
        this.body = body;
        this.lengthsChange = lengthsChange;
        this.waves = new LengthWaves(body);
        this.feet = feet(start);
        this.clearances = new double[body.partCount()];
        this.turningPart = turningPart(start);
        this.settledFootOnSteps = new int[feet.length];
        this.settledFootLiftOffs = new int[feet.length];
        this.footWasOn = new boolean[feet.length];
        // At most 15 feet (a body has at most 16 parts, one of them the torso): 2^15 counts.
        this.settledStepsByFeetOn = new int[1 << feet.length];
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
        List<String> names = new ArrayList<>(NAMES);
        names.removeAll(LEGGED_ONLY);
        return List.copyOf(names);
    }

    /**
     * The part whose turns make a roll: a legged body's torso (the tracked part); for a body
     * without feet whose joints form one chain (a worm, a snake), its middle part along the
     * chain (part n / 2 of a worm of n, as the 2009 program's report counts turns); for any other
     * body the tracked part.
     */
    static int turningPart(BodyDefinition body) {
        if (legged(body)) {
            return body.tracked();
        }
        List<List<Integer>> neighbours = new ArrayList<>();
        for (int i = 0; i < body.partCount(); i++) {
            neighbours.add(new ArrayList<>());
        }
        for (BodyDefinition.Joint joint : body.joints()) {
            neighbours.get(joint.partA()).add(joint.partB());
            neighbours.get(joint.partB()).add(joint.partA());
        }
        int end = -1;
        for (int i = 0; i < body.partCount(); i++) {
            if (neighbours.get(i).size() > 2) {
                return body.tracked();
            }
            if (end < 0 && neighbours.get(i).size() == 1) {
                end = i;
            }
        }
        // A chain, walked from its end of lower index (a worm's tail, part 0).
        int previous = -1;
        int part = end;
        for (int k = 0; k < body.partCount() / 2; k++) {
            int next = neighbours.get(part).get(0) == previous ? neighbours.get(part).get(1) : neighbours.get(part).get(0);
            previous = part;
            part = next;
        }
        return part;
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
        double middleAngle = pose.angle(turningPart);
        double centreX = 0;
        for (int i = 0; i < pose.parts(); i++) {
            centreX += pose.x(i) / pose.parts();
        }
        if (Double.isNaN(firstAngle)) {
            firstAngle = middleAngle;
            firstCentreX = centreX;
        }
        lastAngle = middleAngle;
        lastCentreX = centreX;
        double lowestClearance = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pose.parts(); i++) {
            clearances[i] = clearancePx(i, pose);
            lowestClearance = Math.min(lowestClearance, clearances[i]);
        }
        steps++;
        boolean settled = steps > SETTLING_STEPS;
        if (settled) {
            settledSteps++;
            observeBends(pose);
            if (lengthsChange) {
                waves.observe(pose);
            }
            if (feet.length > 0) {
                observeFeet(lowestClearance > CLEARANCE_PX);
            }
        }
        wasAirborne = lowestClearance > CLEARANCE_PX;
        if (lowestClearance > CLEARANCE_PX) {
            airborneSteps++;
            highestJumpPx = Math.max(highestJumpPx, lowestClearance);
            if (settled) {
                settledAirborneSteps++;
                settledHighestJumpPx = Math.max(settledHighestJumpPx, lowestClearance);
            }
        }
    }

    /** How far part i's lowest corner is above the highest ground under it in {@code pose}, px (negative: below it). */
    private double clearancePx(int i, Pose pose) {
        BodyDefinition.Part part = body.part(i);
        double halfExtent = part.widthPx() / 2 * Math.abs(Math.sin(pose.angle(i)))
                + part.heightPx() / 2 * Math.abs(Math.cos(pose.angle(i)));
        double groundY = ground.isFlat() ? PixelScale.GROUND_TOP_PX : ground.highestYPx(
                pose.x(i) - part.widthPx() / 2 * Math.abs(Math.cos(pose.angle(i)))
                        - part.heightPx() / 2 * Math.abs(Math.sin(pose.angle(i))),
                pose.x(i) + part.widthPx() / 2 * Math.abs(Math.cos(pose.angle(i)))
                        + part.heightPx() / 2 * Math.abs(Math.sin(pose.angle(i))));
        return groundY - (pose.y(i) + halfExtent);
    }

    /** A settled step of a legged body, its parts' {@link #clearances} taken: is the torso up, which feet are down, did it take off. */
    private void observeFeet(boolean airborne) {
        if (clearances[body.tracked()] > CLEARANCE_PX) {
            settledTorsoUpSteps++;
        }
        int on = 0;
        for (int f = 0; f < feet.length; f++) {
            boolean footOn = clearances[feet[f]] <= CLEARANCE_PX;
            if (footOn) {
                settledFootOnSteps[f]++;
                on |= 1 << f;
            } else if (footWasOn[f]) {
                settledFootLiftOffs[f]++;
            }
            footWasOn[f] = footOn;
        }
        settledStepsByFeetOn[on]++;
        if (airborne && !wasAirborne) {
            settledTakeOffs++;
        }
    }

    private void observeBends(Pose pose) {
        for (int j = 0; j < body.jointCount(); j++) {
            BodyDefinition.Joint joint = body.joint(j);
            double bend = Math.abs(Math.IEEEremainder(pose.angle(joint.partB()) - pose.angle(joint.partA()), 2 * Math.PI));
            settledLargestBend = Math.max(settledLargestBend, bend);
            settledJointSteps++;
            if (bend > FOLDED_BEND) {
                settledFoldedJointSteps++;
            }
        }
    }

    /** Net revolutions of the middle segment so far. */
    public double turns() {
        return Double.isNaN(firstAngle) ? 0 : (lastAngle - firstAngle) / (2 * Math.PI);
    }

    /** Share of observed steps with the whole worm off the ground. */
    public double airborneShare() {
        return steps == 0 ? 0 : (double) airborneSteps / steps;
    }

    /** The largest gap between the worm and the ground, in original pixels. */
    public double highestJumpPx() {
        return highestJumpPx;
    }

    /** Share of the steps after the first {@link #SETTLING_STEPS} with the whole worm off the ground. */
    public double settledAirborneShare() {
        return settledSteps == 0 ? 0 : (double) settledAirborneSteps / settledSteps;
    }

    /** The largest gap between the worm and the ground after the first {@link #SETTLING_STEPS} steps, px. */
    public double settledHighestJumpPx() {
        return settledHighestJumpPx;
    }

    /** The largest bend of any gap after the first {@link #SETTLING_STEPS} steps, rad in [0, π]. */
    public double settledLargestBend() {
        return settledLargestBend;
    }

    /** Share of joint-steps after the first {@link #SETTLING_STEPS} steps bent past {@link #FOLDED_BEND}. */
    public double settledFoldedShare() {
        return settledJointSteps == 0 ? 0 : (double) settledFoldedJointSteps / settledJointSteps;
    }

    /** The median over the gaps of how far each gap's length swung after the start, px (see {@link LengthWaves}). */
    public double settledLengthSwingPx() {
        return waves.medianSwingPx();
    }

    /**
     * Whether after the start one wave of length ran the whole worm: the delay from each gap's
     * swings to the next gap's at least one step, the same way for every pair (see {@link LengthWaves}).
     */
    public boolean lengthWaveTravels() {
        return waves.travels();
    }

    /** The delays from each gap's swings to the next gap's, steps: positive runs tail to head. */
    public int[] lengthWaveLags() {
        return waves.lags();
    }

    /** Whether the body has {@link #feet}. */
    public boolean legged() {
        return feet.length > 0;
    }

    /** Share of the settled steps with the tracked part (the torso) off the ground; 0 without feet. */
    public double settledTorsoUpShare() {
        return feet.length == 0 || settledSteps == 0 ? 0 : (double) settledTorsoUpSteps / settledSteps;
    }

    /** For each foot, the share of the settled steps it spent on the ground (within {@link #CLEARANCE_PX}). */
    public double[] settledFootOnShares() {
        double[] shares = new double[feet.length];
        for (int f = 0; f < feet.length; f++) {
            shares[f] = settledSteps == 0 ? 0 : (double) settledFootOnSteps[f] / settledSteps;
        }
        return shares;
    }

    /** For each foot, how often it left the ground after the start. */
    public int[] settledFootLiftOffs() {
        return settledFootLiftOffs.clone();
    }

    /** Which feet step: on the ground and off it each {@link #FOOT_SHARE} of the settled steps, lifting off {@link #REPEATEDLY}. */
    public boolean[] steppingFeet() {
        double[] on = settledFootOnShares();
        boolean[] stepping = new boolean[feet.length];
        for (int f = 0; f < feet.length; f++) {
            stepping[f] = on[f] >= FOOT_SHARE && 1 - on[f] >= FOOT_SHARE && settledFootLiftOffs[f] >= REPEATEDLY;
        }
        return stepping;
    }

    /** Share of the settled steps with some stepping foot on the ground and another off it; 0 with fewer than two. */
    public double settledAlternatingShare() {
        boolean[] stepping = steppingFeet();
        int mask = 0;
        for (int f = 0; f < feet.length; f++) {
            mask |= stepping[f] ? 1 << f : 0;
        }
        long alternating = 0;
        for (int on = 0; on < settledStepsByFeetOn.length; on++) {
            int steppingOn = on & mask;
            if (steppingOn != 0 && steppingOn != mask) {
                alternating += settledStepsByFeetOn[on];
            }
        }
        return settledSteps == 0 ? 0 : (double) alternating / settledSteps;
    }

    /** How often the whole body left the ground after the start; counted for legged bodies only. */
    public int settledTakeOffs() {
        return settledTakeOffs;
    }

    /**
     * Whether a legged body hopped, travel aside: in the air for {@link #HOPPING_AIRBORNE_SHARE}
     * of the settled steps, taking off at least {@link #REPEATEDLY} times.
     */
    private boolean hops() {
        return settledTakeOffs >= REPEATEDLY && settledAirborneShare() >= HOPPING_AIRBORNE_SHARE;
    }

    /**
     * Whether a legged body walked, travel aside: its torso up for {@link #TORSO_UP_SHARE} of the
     * settled steps, at least {@link #STEPPING_FEET} {@linkplain #steppingFeet stepping feet},
     * and some of them on the ground while others are off for {@link #ALTERNATING_SHARE} of them.
     */
    private boolean walks() {
        int stepping = 0;
        for (boolean foot : steppingFeet()) {
            stepping += foot ? 1 : 0;
        }
        return settledTorsoUpShare() >= TORSO_UP_SHARE && stepping >= STEPPING_FEET
                && settledAlternatingShare() >= ALTERNATING_SHARE;
    }

    /** How far the worm's centre moved to the right, in original pixels. */
    public double distancePx() {
        return lastCentreX - firstCentreX;
    }

    /**
     * "hop-rolling" (when a jump after the start lifted it at least {@link #HOP_HEIGHT_PX}) or
     * "rolling" when it turned over at least once; otherwise, when it still travelled its own
     * length forward: for a legged body "hopping" if the whole body was in the air again and
     * again after the start ({@link #HOPPING_AIRBORNE_SHARE}, {@link #REPEATEDLY}), else
     * "walking" if its feet stepped in turn with the torso up ({@link #TORSO_UP_SHARE},
     * {@link #FOOT_SHARE}, {@link #STEPPING_FEET}, {@link #ALTERNATING_SHARE}); then, for
     * any body, "peristaltic" if its joints change length and its gaps' lengths swung at least
     * {@link #PERISTALTIC_SWING_PX} in a wave running the whole worm, else "crawling" (a legged
     * body shuffling or dragging itself along); else "twitching" (spasmodic or stuck).
     */
    public String name() {
        if (Math.abs(turns()) < ROLLING_TURNS) {
            if (distancePx() < body.lengthPx()) {
                return "twitching";
            }
            if (feet.length > 0 && hops()) {
                return "hopping";
            }
            if (feet.length > 0 && walks()) {
                return "walking";
            }
            return lengthsChange && settledLengthSwingPx() >= PERISTALTIC_SWING_PX && lengthWaveTravels()
                    ? "peristaltic" : "crawling";
        }
        return settledHighestJumpPx >= HOP_HEIGHT_PX ? "hop-rolling" : "rolling";
    }

    @Override
    public String toString() {
        String text = String.format(java.util.Locale.ROOT, "%s (%.1f turns, airborne %.0f%% of the time, highest jump "
                        + "%.0f px after step %d", name(), turns(), 100 * settledAirborneShare(), settledHighestJumpPx,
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
            for (int lifts : settledFootLiftOffs) {
                liftOffs.append(liftOffs.length() == 0 ? "" : " ").append(lifts);
            }
            text += String.format(java.util.Locale.ROOT, "; torso up %.0f%%, feet down %s, lift-offs %s, stepping feet "
                            + "alternate %.0f%%, %d take-offs", 100 * settledTorsoUpShare(), onShares, liftOffs,
                    100 * settledAlternatingShare(), settledTakeOffs);
        }
        return text + ")";
    }
}
