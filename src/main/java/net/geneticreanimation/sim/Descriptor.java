package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Keyed;

/**
 * A behaviour descriptor, by the name the {@code descriptors} setting uses: one number that says
 * how a life moved, read from a {@link GaitMeasure} after the start ({@link Gait#SETTLING_STEPS}),
 * with a range that novelty search scales distances by and MAP-Elites cuts into cells (a value
 * beyond it counts at its edge). Each is declared once in {@link #ALL}; a new one is an entry
 * there. Immutable.
 *
 * @param key     the name settings use
 * @param help    what it is, for help texts
 * @param unit    its unit
 * @param low     the low end of its range
 * @param high    the high end of its range
 * @param measure the gait measure it reads
 * @param foot    for a {@linkplain GaitMeasure#perFoot per-foot} measure, which foot (0-based); else -1
 */
public record Descriptor(String key, String help, String unit, double low, double high, GaitMeasure measure,
                         int foot) implements Keyed {
    /** The most feet a duty factor is declared for. */
    public static final int MAX_FOOT = 8;

    /** Every descriptor, in the order help lists them. */
    public static final List<Descriptor> ALL = all();

    public Descriptor {
        if (!(low < high)) {
            throw new IllegalArgumentException(key + ": the range's low must be below its high");
        }
        if (measure.perFoot() != foot >= 0) {
            throw new IllegalArgumentException(key + ": a foot is named exactly for a per-foot measure");
        }
    }

    private static List<Descriptor> all() {
        List<Descriptor> all = new ArrayList<>(List.of(
                new Descriptor("airborne", "share of steps with the whole body off the ground", "share", 0, 1,
                        GaitMeasure.SETTLED_AIRBORNE_SHARE, -1),
                new Descriptor("turns", "net revolutions of the turning part, clockwise positive", "rev", -10, 10,
                        GaitMeasure.SETTLED_TURNS, -1),
                new Descriptor("height", "the tracked part's mean height above the ground", "px", 0, 50,
                        GaitMeasure.TRACKED_HEIGHT, -1),
                new Descriptor("swing", "the median gap's length swing, 10th to 90th percentile", "px", 0, 20,
                        GaitMeasure.GAP_SWING, -1),
                new Descriptor("jump", "the highest the whole body got off the ground", "px", 0, 100,
                        GaitMeasure.SETTLED_HIGHEST_JUMP, -1)));
        IntStream.range(0, MAX_FOOT).forEach(f -> all.add(new Descriptor("duty-" + (f + 1), "foot " + (f + 1)
                + "'s share of steps on the ground (its duty factor; bodies with feet)", "share", 0, 1,
                GaitMeasure.FOOT_ON_SHARE, f)));
        return List.copyOf(all);
    }

    /** The descriptor named {@code key}, if any. */
    public static java.util.Optional<Descriptor> ofKey(String key) {
        return Keyed.byKey(ALL, key);
    }

    /** Its value for the life {@code gait} observed. */
    public double of(Gait gait) {
        return foot < 0 ? gait.value(measure) : gait.values(measure)[foot];
    }

    /**
     * Why a run of {@code start} (the starting body, whose parts name the feet) cannot be
     * described by it, or null if it can: a duty factor needs its foot.
     */
    public String problemFor(BodyDefinition start) {
        int feet = Gait.feet(start).length;
        if (foot >= feet) {
            return "descriptor " + key + " needs a body with " + (foot + 1) + " feet; body " + start.name() + " has "
                    + feet;
        }
        return null;
    }

    /** The values of {@code descriptors} for the life {@code gait} observed, in their order. */
    public static double[] values(List<Descriptor> descriptors, Gait gait) {
        double[] values = new double[descriptors.size()];
        for (int d = 0; d < values.length; d++) {
            values[d] = descriptors.get(d).of(gait);
        }
        return values;
    }
}
