package net.geneticreanimation.evolution;

import java.util.random.RandomGenerator;

/**
 * The original's single-point crossover: a cut c is drawn uniformly from 0 .. L-1 and the child
 * takes genes 0 .. c-1 from the first parent and c .. L-1 from the second. (A cut of 0 copies
 * the second parent.) Stateless and thread-safe.
 */
public final class Crossover {
    private Crossover() {
    }

    public static Genome cross(Genome first, Genome second, RandomGenerator random) {
        return cutAt(first, second, random.nextInt(first.length()));
    }

    /** The child of a cut at {@code cut}: genes before it from {@code first}, the rest from {@code second}. */
    public static Genome cutAt(Genome first, Genome second, int cut) {
        if (first.length() != second.length()) {
            throw new IllegalArgumentException(
                    "parents differ in length: " + first.length() + " and " + second.length());
        }
        if (cut < 0 || cut >= first.length()) {
            throw new IllegalArgumentException("cut " + cut + " outside 0.." + (first.length() - 1));
        }
        double[] child = second.genes();
        System.arraycopy(first.genes(), 0, child, 0, cut);
        return new Genome(child);
    }
}
