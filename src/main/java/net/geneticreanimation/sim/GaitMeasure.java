package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Terrain;

/**
 * What the gait analysis measures in a life, each declared once: what is taken from every step,
 * over which steps ({@link Window}), for which bodies, and in what unit. {@link Gait} feeds every
 * measure each step; {@link GaitRule}s name gaits from their values and behaviour descriptors
 * read the same values. A new measure is one constant here.
 */
public enum GaitMeasure {
    /** Net revolutions of the turning part ({@link #turningPart}). */
    TURNS("turns", "rev", Window.LIFE, false, "net revolutions of the turning part, clockwise on screen positive") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Travel(step -> step.pose().angle(body.turningPart()), 2 * Math.PI);
        }
    },
    /** How far the parts' mean x moved to the right. */
    DISTANCE("distance", "px", Window.LIFE, false, "how far the parts' mean x moved to the right") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Travel(GaitStep::centreXPx, 1);
        }
    },
    AIRBORNE_SHARE("airborne-share", "share", Window.LIFE, false, "share of steps with the whole body off the ground") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Share(GaitStep::airborne);
        }
    },
    HIGHEST_JUMP("highest-jump", "px", Window.LIFE, false, "the lowest corner's largest clearance with the whole body up") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Highest(step -> step.airborne() ? step.lowest() : 0);
        }
    },
    SETTLED_TURNS("settled-turns", "rev", Window.SETTLED, false, "turns after the start") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return TURNS.tally(body);
        }
    },
    SETTLED_AIRBORNE_SHARE("settled-airborne-share", "share", Window.SETTLED, false, "the airborne share after the start") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return AIRBORNE_SHARE.tally(body);
        }
    },
    SETTLED_HIGHEST_JUMP("settled-highest-jump", "px", Window.SETTLED, false, "the highest jump after the start") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return HIGHEST_JUMP.tally(body);
        }
    },
    LARGEST_BEND("largest-bend", "rad", Window.SETTLED, false, "the largest bend of any gap") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Highest(step -> {
                double largest = 0;
                for (double bend : step.bends()) {
                    largest = Math.max(largest, bend);
                }
                return largest;
            });
        }
    },
    FOLDED_SHARE("folded-share", "share", Window.SETTLED, false, "share of gap-steps bent past Gait.FOLDED_BEND") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Folded();
        }
    },
    /** The median over the gaps of each gap's length swing, its 10th to 90th percentile ({@link LengthWaves}). */
    GAP_SWING("gap-swing", "px", Window.SETTLED, false, "the median over the gaps of how far each one's length swung") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Waves(body.body());
        }
    },
    TRACKED_HEIGHT("tracked-height", "px", Window.SETTLED, false, "the tracked part's mean clearance above the ground") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Mean(step -> step.clearances()[body.body().tracked()]);
        }
    },
    TORSO_UP_SHARE("torso-up-share", "share", Window.SETTLED, true, "share of steps with the torso off the ground") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Share(step -> step.clearances()[body.body().tracked()] > Gait.CLEARANCE_PX);
        }
    },
    /** Each foot's share of the steps on the ground: Cully et al.'s duty factor. */
    FOOT_ON_SHARE("foot-on-share", "share", Window.SETTLED, true, "each foot's share of steps on the ground") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.FeetOn(body.feet().length);
        }
    },
    FOOT_LIFT_OFFS("foot-lift-offs", "count", Window.SETTLED, true, "how often each foot left the ground") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.LiftOffs(body.feet().length);
        }
    },
    /** Steps with some stepping foot ({@link Gait#steppingFeet}) on the ground and another off it. */
    ALTERNATING_SHARE("alternating-share", "share", Window.SETTLED, true, "share of steps with the stepping feet out of phase") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Alternating(body.feet().length);
        }
    },
    TAKE_OFFS("take-offs", "count", Window.SETTLED, true, "how often the whole body left the ground") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Count(step -> step.airborne() && !step.wasAirborne());
        }
    },
    /**
     * Whole-body take-offs after the start whose flight lifted the lowest part's centre ({@link
     * Task#clearancePx}, model 2's jump measure) at least {@link Gait#LEAP_HEIGHT_PX} above the ground.
     */
    LEAPS("leaps", "count", Window.SETTLED, false, "how often the whole body left the ground and its lowest part"
            + " centre rose Gait.LEAP_HEIGHT_PX") {
        @Override
        GaitTallies.Tally tally(Of body) {
            return new GaitTallies.Leaps(body.ground());
        }
    };

    /** Which steps a measure takes. */
    public enum Window {
        /** Every step. */
        LIFE,
        /** The steps after the first {@link Gait#SETTLING_STEPS}: the start's drop left out. */
        SETTLED
    }

    private final String key;
    private final String unit;
    private final Window window;
    private final boolean leggedOnly;
    private final String help;

    GaitMeasure(String key, String unit, Window window, boolean leggedOnly, String help) {
        this.key = key;
        this.unit = unit;
        this.window = window;
        this.leggedOnly = leggedOnly;
        this.help = help;
    }

    public String key() {
        return key;
    }

    public String unit() {
        return unit;
    }

    public Window window() {
        return window;
    }

    /** Whether only a body with {@linkplain Gait#feet feet} has it (0 for the others). */
    public boolean leggedOnly() {
        return leggedOnly;
    }

    public String help() {
        return help;
    }

    /** Whether it has one value per foot rather than one value. */
    public boolean perFoot() {
        return this == FOOT_ON_SHARE || this == FOOT_LIFT_OFFS;
    }

    /** A fresh tally of this measure for {@code body}. */
    abstract GaitTallies.Tally tally(Of body);

    /**
     * The part whose turns make a roll: a legged body's torso (the tracked part); for a body
     * without feet whose joints form one chain (a worm, a snake), its middle part along the
     * chain (part n / 2 of a worm of n, as the 2009 program's report counts turns); for any other
     * body the tracked part.
     */
    static int turningPart(BodyDefinition body) {
        if (Gait.legged(body)) {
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

    /** The parts of a body the measures read. */
    record Of(BodyDefinition body, int[] feet, int turningPart, Terrain ground) {
    }
}
