package net.geneticreanimation.creature;

import java.util.List;
import net.geneticreanimation.base.Parameter;

/**
 * The brain's input vector as a function of the body's state: the chosen kinds' values, kind
 * after kind in the order chosen, each kind's values by part or joint. Input k is fed to
 * brain node k (see {@code BrainLayout}). The original is {@link #ORIGINAL}: height alone.
 * Immutable and thread-safe; {@link #read} allocates nothing.
 *
 * @param kinds           the kinds, in order, each at most once; at least one
 * @param sinePeriodSteps the period of {@link SensorKind#SINE}, physics steps; at least 2
 */
public record Sensors(List<SensorKind> kinds, int sinePeriodSteps) {
    public static final int MIN_SINE_PERIOD = 2;
    public static final int MAX_SINE_PERIOD = 1_000_000;
    /** One second at the original's 60 steps per second. */
    public static final int DEFAULT_SINE_PERIOD = 60;
    public static final Parameter INPUTS = Parameter.typed("inputs", "height", "LIST",
            "What the brain senses each step, fed to its first nodes in this order: " + SensorKind.described()
            + ". See docs/model.md.");
    public static final Parameter SINE_PERIOD = Parameter.whole("sine-period", MIN_SINE_PERIOD, MAX_SINE_PERIOD,
            Integer.toString(DEFAULT_SINE_PERIOD), "STEPS",
            "Period of the sine input in physics steps (60 steps = 1 s); used when inputs lists sine.")
            .labelled("sine period (steps)");
    public static final Sensors ORIGINAL = new Sensors(List.of(SensorKind.HEIGHT), DEFAULT_SINE_PERIOD);

    public Sensors {
        kinds = List.copyOf(kinds);
        if (kinds.isEmpty() || kinds.stream().distinct().count() != kinds.size()) {
            throw new IllegalArgumentException("sensors need at least one kind, each once: " + kinds);
        }
        SINE_PERIOD.check(sinePeriodSteps);
    }

    /** How many values {@link #read} gives for {@code body}. */
    public int count(BodyDefinition body) {
        int count = 0;
        for (SensorKind kind : kinds) {
            count += kind.count(body);
        }
        return count;
    }

    /**
     * Writes the input vector for {@code body} after {@code step} physics steps into
     * {@code inputs}, which must hold {@link #count} values.
     */
    public void read(SensedBody body, int step, double[] inputs) {
        int k = 0;
        // Indexed, not for-each: an iterator per step would be the only allocation of a life.
        for (int kindIndex = 0; kindIndex < kinds.size(); kindIndex++) {
            k = kinds.get(kindIndex).read(body, step, sinePeriodSteps, inputs, k);
        }
    }
}
