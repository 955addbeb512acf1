package net.geneticreanimation.sim;

import java.util.function.ToDoubleFunction;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.SensedBody;
import net.geneticreanimation.creature.Terrain;

/**
 * The tallies of the {@link GaitMeasure}s: what each kind of measure accumulates step by step
 * (a travel, a share of steps, a count, a highest, a mean, ...). Not thread-safe.
 */
final class GaitTallies {
    private GaitTallies() {
    }

    /** What a measure accumulates, step by step; its values read at any time. Not thread-safe. */
    abstract static class Tally {
        abstract void add(GaitStep step);

        /** Its values: one, or one per foot; {@code gait} for a measure that reads others. */
        abstract double[] values(Gait gait);
    }

    /** A value's change from the first step taken to the last, over {@code scale}; 0 before any step. */
    static final class Travel extends Tally {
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
    static final class Share extends Tally {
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
    static final class Count extends Tally {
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
    static final class Highest extends Tally {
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
    static final class Mean extends Tally {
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

    static final class Folded extends Tally {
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

    static final class FeetOn extends Tally {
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
    static final class LiftOffs extends Tally {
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
    static final class Alternating extends Tally {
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

    /** Flights (the whole body off the ground) in which the lowest part centre rose {@link Gait#LEAP_HEIGHT_PX}, each counted once. */
    static final class Leaps extends Tally {
        private final Terrain ground;
        private boolean counted;
        private int leaps;

        Leaps(Terrain ground) {
            this.ground = ground;
        }

        @Override
        void add(GaitStep step) {
            if (!step.airborne() || !step.wasAirborne()) {
                // Landed, or a new flight begins.
                counted = false;
            }
            if (step.airborne() && !counted && Task.clearancePx(new OnGround(step.pose(), ground)) >= Gait.LEAP_HEIGHT_PX) {
                leaps++;
                counted = true;
            }
        }

        @Override
        double[] values(Gait gait) {
            return new double[] {leaps};
        }
    }

    /** A pose over its ground, as the tasks read a body. */
    private record OnGround(Pose pose, Terrain ground) implements SensedBody {
        @Override
        public int parts() {
            return pose.parts();
        }

        @Override
        public double xPx(int i) {
            return pose.x(i);
        }

        @Override
        public double yPx(int i) {
            return pose.y(i);
        }

        @Override
        public double angle(int i) {
            return pose.angle(i);
        }

        @Override
        public boolean touchesGround(int i) {
            return pose.touches(i);
        }

        @Override
        public double groundYPx(double xPx) {
            return ground.groundYPx(xPx);
        }
    }
}
