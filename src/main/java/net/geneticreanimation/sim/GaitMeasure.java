package net.geneticreanimation.sim;

import java.util.function.ToDoubleFunction;
import net.geneticreanimation.creature.BodyDefinition;

/**
 * What the gait analysis measures in a life, each declared once: what is taken from every step,
 * over which steps ({@link Window}), for which bodies, and in what unit. {@link Gait} feeds every
 * measure each step; {@link GaitRule}s name gaits from their values and behaviour descriptors
 * read the same values. A new measure is one constant here.
 */
public enum GaitMeasure {
    /** Net revolutions of the turning part ({@link Gait#turningPart}). */
    TURNS("turns", "rev", Window.LIFE, false, "net revolutions of the turning part, clockwise on screen positive") {
        @Override
        Tally tally(Of body) {
            return new Travel(step -> step.pose().angle(body.turningPart()), 2 * Math.PI);
        }
    },
    /** How far the parts' mean x moved to the right. */
    DISTANCE("distance", "px", Window.LIFE, false, "how far the parts' mean x moved to the right") {
        @Override
        Tally tally(Of body) {
            return new Travel(GaitStep::centreXPx, 1);
        }
    },
    AIRBORNE_SHARE("airborne-share", "share", Window.LIFE, false, "share of steps with the whole body off the ground") {
        @Override
        Tally tally(Of body) {
            return new Share(GaitStep::airborne);
        }
    },
    HIGHEST_JUMP("highest-jump", "px", Window.LIFE, false, "the lowest corner's largest clearance with the whole body up") {
        @Override
        Tally tally(Of body) {
            return new Highest(step -> step.airborne() ? step.lowest() : 0);
        }
    },
    SETTLED_TURNS("settled-turns", "rev", Window.SETTLED, false, "turns after the start") {
        @Override
        Tally tally(Of body) {
            return TURNS.tally(body);
        }
    },
    SETTLED_AIRBORNE_SHARE("settled-airborne-share", "share", Window.SETTLED, false, "the airborne share after the start") {
        @Override
        Tally tally(Of body) {
            return AIRBORNE_SHARE.tally(body);
        }
    },
    SETTLED_HIGHEST_JUMP("settled-highest-jump", "px", Window.SETTLED, false, "the highest jump after the start") {
        @Override
        Tally tally(Of body) {
            return HIGHEST_JUMP.tally(body);
        }
    },
    LARGEST_BEND("largest-bend", "rad", Window.SETTLED, false, "the largest bend of any gap") {
        @Override
        Tally tally(Of body) {
            return new Highest(step -> {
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
        Tally tally(Of body) {
            return new Folded();
        }
    },
    /** The median over the gaps of each gap's length swing, its 10th to 90th percentile ({@link LengthWaves}). */
    GAP_SWING("gap-swing", "px", Window.SETTLED, false, "the median over the gaps of how far each one's length swung") {
        @Override
        Tally tally(Of body) {
            return new Waves(body.body());
        }
    },
    TRACKED_HEIGHT("tracked-height", "px", Window.SETTLED, false, "the tracked part's mean clearance above the ground") {
        @Override
        Tally tally(Of body) {
            return new Mean(step -> step.clearances()[body.body().tracked()]);
        }
    },
    TORSO_UP_SHARE("torso-up-share", "share", Window.SETTLED, true, "share of steps with the torso off the ground") {
        @Override
        Tally tally(Of body) {
            return new Share(step -> step.clearances()[body.body().tracked()] > Gait.CLEARANCE_PX);
        }
    },
    /** Each foot's share of the steps on the ground: Cully et al.'s duty factor. */
    FOOT_ON_SHARE("foot-on-share", "share", Window.SETTLED, true, "each foot's share of steps on the ground") {
        @Override
        Tally tally(Of body) {
            return new FeetOn(body.feet().length);
        }
    },
    FOOT_LIFT_OFFS("foot-lift-offs", "count", Window.SETTLED, true, "how often each foot left the ground") {
        @Override
        Tally tally(Of body) {
            return new LiftOffs(body.feet().length);
        }
    },
    /** Steps with some stepping foot ({@link Gait#steppingFeet}) on the ground and another off it. */
    ALTERNATING_SHARE("alternating-share", "share", Window.SETTLED, true, "share of steps with the stepping feet out of phase") {
        @Override
        Tally tally(Of body) {
            return new Alternating(body.feet().length);
        }
    },
    TAKE_OFFS("take-offs", "count", Window.SETTLED, true, "how often the whole body left the ground") {
        @Override
        Tally tally(Of body) {
            return new Count(step -> step.airborne() && !step.wasAirborne());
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
    abstract Tally tally(Of body);

    /** The parts of a body the measures read. */
    record Of(BodyDefinition body, int[] feet, int turningPart) {
    }

    /** What a measure accumulates, step by step; its values read at any time. Not thread-safe. */
    abstract static class Tally {
        abstract void add(GaitStep step);

        /** Its values: one, or one per foot; {@code gait} for a measure that reads others. */
        abstract double[] values(Gait gait);
    }

    /** A value's change from the first step taken to the last, over {@code scale}; 0 before any step. */
    private static final class Travel extends Tally {
        private final ToDoubleFunction<GaitStep> value;
        private final double scale;
        private double first = Double.NaN;
        private double last;

        Travel(ToDoubleFunction<GaitStep> value, double scale) {
            this.value = value;
            this.scale = scale;
        }

        @Override
        void add(GaitStep step) {
            last = value.applyAsDouble(step);
            if (Double.isNaN(first)) {
                first = last;
            }
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {Double.isNaN(first) ? 0 : (last - first) / scale};
        }
    }

    /** The share of the steps taken for which a test holds; 0 before any step. */
    private static final class Share extends Tally {
        private final java.util.function.Predicate<GaitStep> test;
        private int steps;
        private int hits;

        Share(java.util.function.Predicate<GaitStep> test) {
            this.test = test;
        }

        @Override
        void add(GaitStep step) {
            steps++;
            hits += test.test(step) ? 1 : 0;
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {steps == 0 ? 0 : (double) hits / steps};
        }
    }

    /** How many steps a test held for. */
    private static final class Count extends Tally {
        private final java.util.function.Predicate<GaitStep> test;
        private int hits;

        Count(java.util.function.Predicate<GaitStep> test) {
            this.test = test;
        }

        @Override
        void add(GaitStep step) {
            hits += test.test(step) ? 1 : 0;
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {hits};
        }
    }

    /** The largest of a value and 0. */
    private static final class Highest extends Tally {
        private final ToDoubleFunction<GaitStep> value;
        private double highest;

        Highest(ToDoubleFunction<GaitStep> value) {
            this.value = value;
        }

        @Override
        void add(GaitStep step) {
            highest = Math.max(highest, value.applyAsDouble(step));
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {highest};
        }
    }

    /** A value's mean over the steps taken; 0 before any step. */
    private static final class Mean extends Tally {
        private final ToDoubleFunction<GaitStep> value;
        private int steps;
        private double sum;

        Mean(ToDoubleFunction<GaitStep> value) {
            this.value = value;
        }

        @Override
        void add(GaitStep step) {
            steps++;
            sum += value.applyAsDouble(step);
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {steps == 0 ? 0 : sum / steps};
        }
    }

    private static final class Folded extends Tally {
        private long gapSteps;
        private long folded;

        @Override
        void add(GaitStep step) {
            for (double bend : step.bends()) {
                gapSteps++;
                folded += bend > Gait.FOLDED_BEND ? 1 : 0;
            }
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {gapSteps == 0 ? 0 : (double) folded / gapSteps};
        }
    }

    /** Every gap's length at every step, for the swing and the waves ({@link LengthWaves}). */
    static final class Waves extends Tally {
        final LengthWaves waves;

        Waves(BodyDefinition body) {
            this.waves = new LengthWaves(body);
        }

        @Override
        void add(GaitStep step) {
            waves.observe(step.pose());
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {waves.medianSwingPx()};
        }
    }

    private static final class FeetOn extends Tally {
        private final int[] on;
        private int steps;

        FeetOn(int feet) {
            this.on = new int[feet];
        }

        @Override
        void add(GaitStep step) {
            steps++;
            for (int f = 0; f < on.length; f++) {
                on[f] += step.footOn(f) ? 1 : 0;
            }
        }

        @Override
        double[] values(Gait gait) {
            double[] shares = new double[on.length];
            for (int f = 0; f < on.length; f++) {
                shares[f] = steps == 0 ? 0 : (double) on[f] / steps;
            }
            return shares;
        }
    }

    /** How often each foot left the ground: off in a step after one it was on in (none before the first). */
    private static final class LiftOffs extends Tally {
        private final int[] liftOffs;
        private int wasOn;

        LiftOffs(int feet) {
            this.liftOffs = new int[feet];
        }

        @Override
        void add(GaitStep step) {
            for (int f = 0; f < liftOffs.length; f++) {
                liftOffs[f] += !step.footOn(f) && (wasOn & 1 << f) != 0 ? 1 : 0;
            }
            wasOn = step.feetOn();
        }

        @Override
        double[] values(Gait gait) {
            double[] counts = new double[liftOffs.length];
            for (int f = 0; f < counts.length; f++) {
                counts[f] = liftOffs[f];
            }
            return counts;
        }
    }

    /** The steps by which feet were on the ground, read against the feet that step. */
    private static final class Alternating extends Tally {
        /** Steps by which feet were on the ground: bit f of the index is foot f (at most 15 feet: 2^15 counts). */
        private final int[] stepsByFeetOn;
        private int steps;

        Alternating(int feet) {
            this.stepsByFeetOn = new int[1 << feet];
        }

        @Override
        void add(GaitStep step) {
            steps++;
            stepsByFeetOn[step.feetOn()]++;
        }

        @Override
        double[] values(Gait gait) {
            boolean[] stepping = gait.steppingFeet();
            int mask = 0;
            for (int f = 0; f < stepping.length; f++) {
                mask |= stepping[f] ? 1 << f : 0;
            }
            long alternating = 0;
            for (int on = 0; on < stepsByFeetOn.length; on++) {
                int steppingOn = on & mask;
                if (steppingOn != 0 && steppingOn != mask) {
                    alternating += stepsByFeetOn[on];
                }
            }
            return new double[] {steps == 0 ? 0 : (double) alternating / steps};
        }
    }
}
