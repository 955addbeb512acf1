package net.geneticreanimation.evolution;

import java.util.random.RandomGenerator;
import net.geneticreanimation.base.Keyed;

/**
 * How two parents make a child, by the name the {@code crossover} setting uses. Each kind owns
 * its draw; {@link #ONE_POINT} is the original's and draws exactly what {@link Crossover#cross}
 * draws. The child's genes come from the parents unchanged, each from one of them. Stateless and
 * thread-safe.
 */
public enum CrossoverKind implements Keyed {
    /** The original's: one cut c uniform in 0 .. L-1, genes before it from the first parent. */
    ONE_POINT("one-point", "the original's: one cut, the genes before it from the first parent") {
        @Override
        public Genome cross(Genome first, Genome second, RandomGenerator random) {
            return Crossover.cross(first, second, random);
        }
    },
    /**
     * Two cuts a and b, each uniform in 0 .. L-1 (drawn in that order): the genes from
     * min(a, b) up to but excluding max(a, b) come from the first parent, the rest from the
     * second (equal cuts copy the second).
     */
    TWO_POINT("two-point", "two cuts, the genes between them from the first parent") {
        @Override
        public Genome cross(Genome first, Genome second, RandomGenerator random) {
            requireSameLength(first, second);
            int a = random.nextInt(first.length());
            int b = random.nextInt(first.length());
            return between(first, second, Math.min(a, b), Math.max(a, b));
        }
    },
    /** Each gene, independently and in order, from either parent with probability 1/2. */
    UNIFORM("uniform", "each gene from either parent, equally likely") {
        @Override
        public Genome cross(Genome first, Genome second, RandomGenerator random) {
            requireSameLength(first, second);
            double[] child = second.genes();
            for (int i = 0; i < child.length; i++) {
                if (random.nextBoolean()) {
                    child[i] = first.gene(i);
                }
            }
            return new Genome(child);
        }
    };

    private final String key;
    private final String description;

    CrossoverKind(String key, String description) {
        this.key = key;
        this.description = description;
    }

    /** The child of {@code first} and {@code second}. */
    public abstract Genome cross(Genome first, Genome second, RandomGenerator random);

    /** The child with genes {@code from} up to but excluding {@code to} of {@code first}, the rest of {@code second}. */
    static Genome between(Genome first, Genome second, int from, int to) {
        requireSameLength(first, second);
        if (from < 0 || from > to || to > first.length()) {
            throw new IllegalArgumentException("cuts " + from + ", " + to + " outside 0.." + first.length());
        }
        double[] child = second.genes();
        System.arraycopy(first.genes(), from, child, from, to - from);
        return new Genome(child);
    }

    private static void requireSameLength(Genome first, Genome second) {
        if (first.length() != second.length()) {
            throw new IllegalArgumentException(
                    "parents differ in length: " + first.length() + " and " + second.length());
        }
    }

    /** The name the {@code crossover} setting uses. */
    public String key() {
        return key;
    }

    /** What it does, in a few words, for help texts. */
    public String description() {
        return description;
    }
}
