package net.geneticreanimation.evolution;

import java.util.SplittableRandom;

/**
 * The run's randomness: one seed, and from it one generator per generation that depends on
 * the seed and the generation number alone. A resumed run therefore draws exactly what an
 * uninterrupted run would have drawn, without replaying earlier generations' streams.
 * Stateless and thread-safe.
 */
public final class RunRandom {
    private RunRandom() {
    }

    /** The root generator of generation {@code number} of the run seeded with {@code seed}. */
    public static SplittableRandom forGeneration(long seed, int number) {
        if (number < 0) {
            throw new IllegalArgumentException("generation number must be >= 0, was " + number);
        }
        // Two rounds of a 64-bit finaliser so that neighbouring seeds and generations land far apart.
        return new SplittableRandom(mix(mix(seed) + number));
    }

    /** Stafford's variant 13 of the MurmurHash3 finaliser: a bijection on 64-bit values. */
    static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }
}
