package net.geneticreanimation.evolution;

import java.util.Arrays;

/**
 * How a life moved, as numbers (behaviour descriptors, in the order a run names them), for the
 * searches that breed by behaviour; {@link #NONE} when the evaluation measured none. Immutable:
 * the array is copied in and out.
 */
public final class Behaviour {
    /** No descriptors measured. */
    public static final Behaviour NONE = new Behaviour(new double[0]);

    private final double[] values;

    public Behaviour(double[] values) {
        this.values = values.clone();
    }

    public double[] values() {
        return values.clone();
    }

    /** Descriptor d's value. */
    public double value(int d) {
        return values[d];
    }

    public int size() {
        return values.length;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Behaviour behaviour && Arrays.equals(values, behaviour.values);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(values);
    }

    @Override
    public String toString() {
        return Arrays.toString(values);
    }
}
