package net.geneticreanimation.experiment;

import java.util.List;
import java.util.stream.LongStream;

/**
 * The seeds of an experiment: every whole number from {@code first} to {@code last}. Immutable.
 */
public record Seeds(long first, long last) {
    /** More runs per arm than anyone waits for; guards against a typo such as 1-1000000. */
    public static final long MAX_COUNT = 100_000;

    public Seeds {
        if (last < first || last - first >= MAX_COUNT) {
            throw new IllegalArgumentException("seeds " + first + "-" + last + " are not a range of 1.." + MAX_COUNT
                    + " seeds");
        }
    }

    /**
     * Reads {@code A-B} or a single seed {@code A}; null if {@code text} is neither. Seeds are
     * whole numbers; negative ones are allowed by the program but not here, since "-" divides.
     */
    public static Seeds parse(String text) {
        String[] parts = text.strip().split("-", -1);
        try {
            if (parts.length == 1) {
                long seed = Long.parseLong(parts[0].strip());
                return seed >= 0 ? new Seeds(seed, seed) : null;
            }
            if (parts.length == 2) {
                long first = Long.parseLong(parts[0].strip());
                long last = Long.parseLong(parts[1].strip());
                return first >= 0 && last >= first && last - first < MAX_COUNT ? new Seeds(first, last) : null;
            }
        } catch (NumberFormatException e) {
            return null;
        }
        return null;
    }

    public int count() {
        return (int) (last - first + 1);
    }

    public List<Long> list() {
        return LongStream.rangeClosed(first, last).boxed().toList();
    }

    @Override
    public String toString() {
        return first == last ? Long.toString(first) : first + "-" + last;
    }
}
