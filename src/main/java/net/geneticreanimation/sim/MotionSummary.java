package net.geneticreanimation.sim;

import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The figures by which a set of worms is compared with the 2009 program's on the same genomes:
 * fitness percentiles, how many move forward, how much they fly and roll, and their gaits.
 * Shares and percentiles are over the worms whose simulation did not fail, as the original's
 * statistics left out its vanished worms. Percentiles interpolate linearly between ranks.
 * Immutable.
 *
 * @param worms                 how many worms
 * @param failed                how many of them failed
 * @param fitnessP10            10th percentile of fitness, px
 * @param fitnessMedian         median fitness, px
 * @param fitnessP90            90th percentile of fitness, px
 * @param movingShare           share moving more than {@link #MOVING_PX} forward
 * @param farShare              share moving more than {@link #FAR_PX} forward
 * @param settledAirborneMedian median share of steps airborne after the start
 * @param settledJumpMedian     median highest jump after the start, px
 * @param jumpingShare          share with a jump of at least {@link #JUMP_PX} after the start
 * @param rollingShare          share turning over at least once
 * @param largestBend           the largest bend of any gap of any worm after the start, rad
 * @param foldedShare           share of all joint-steps after the start bent past {@link Gait#FOLDED_BEND}
 * @param gaits                 how many worms have each gait, in the order of {@link Gait#NAMES}:
 *                              rolling, hop-rolling, (walking, hopping, when any body has feet),
 *                              peristaltic, crawling, twitching, failed
 */
public record MotionSummary(int worms, int failed, double fitnessP10, double fitnessMedian, double fitnessP90,
                            double movingShare, double farShare, double settledAirborneMedian,
                            double settledJumpMedian, double jumpingShare, double rollingShare, double largestBend,
                            double foldedShare, Map<String, Integer> gaits) {
    /** "Moving" means more than this forward, px. */
    public static final double MOVING_PX = 20;
    /** "Moving far" means more than this forward, px: two and a half segment lengths. */
    public static final double FAR_PX = 50;
    /** "Jumping" means the whole worm this far off the ground after the start, px: a segment's length. */
    public static final double JUMP_PX = 20;

    public MotionSummary {
        gaits = Collections.unmodifiableMap(new LinkedHashMap<>(gaits));
    }

    public static MotionSummary of(List<Motion> motions) {
        List<Motion> sound = motions.stream().filter(m -> !m.failed()).toList();
        Map<String, Integer> gaits = new LinkedHashMap<>();
        Gait.names(motions.stream().anyMatch(Motion::legged)).forEach(name -> gaits.put(name, 0));
        motions.forEach(m -> gaits.merge(m.gait(), 1, Integer::sum));
        double[] fitness = sorted(sound.stream().mapToDouble(Motion::fitness).toArray());
        return new MotionSummary(motions.size(), motions.size() - sound.size(),
                percentile(fitness, 10), percentile(fitness, 50), percentile(fitness, 90),
                share(sound, sound.stream().filter(m -> m.fitness() > MOVING_PX).count()),
                share(sound, sound.stream().filter(m -> m.fitness() > FAR_PX).count()),
                percentile(sorted(sound.stream().mapToDouble(Motion::settledAirborneShare).toArray()), 50),
                percentile(sorted(sound.stream().mapToDouble(Motion::settledHighestJumpPx).toArray()), 50),
                share(sound, sound.stream().filter(m -> m.settledHighestJumpPx() >= JUMP_PX).count()),
                share(sound, sound.stream().filter(Motion::rolls).count()),
                sound.stream().mapToDouble(Motion::settledLargestBend).max().orElse(Double.NaN),
                // Every worm of a set lives as many steps with as many joints, so the mean of the
                // shares is the share of all their joint-steps.
                sound.stream().mapToDouble(Motion::settledFoldedShare).average().orElse(Double.NaN),
                gaits);
    }

    /** How many worms have gait {@code name}. */
    public int gait(String name) {
        return gaits.getOrDefault(name, 0);
    }

    /** The gait counts as numbers in the order of {@link #gaitNames()}, "3 / 0 / 1 / 6 / 0 / 0". */
    public String gaitCounts() {
        StringBuilder text = new StringBuilder();
        for (String name : gaits.keySet()) {
            text.append(text.length() == 0 ? "" : " / ").append(gait(name));
        }
        return text.toString();
    }

    /**
     * The gait names in the order of {@link #gaitCounts()}: "rolling / hop-rolling / peristaltic /
     * crawling / twitching / failed", with walking and hopping after hop-rolling when any body has feet.
     */
    public String gaitNames() {
        return String.join(" / ", gaits.keySet());
    }

    private static double[] sorted(double[] values) {
        Arrays.sort(values);
        return values;
    }

    private static double share(List<Motion> of, long count) {
        return of.isEmpty() ? Double.NaN : (double) count / of.size();
    }

    /** The p-th percentile of sorted values, interpolating linearly between ranks; NaN if there are none. */
    public static double percentile(double[] sorted, double p) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        double rank = p / 100 * (sorted.length - 1);
        int below = (int) Math.floor(rank);
        int above = Math.min(below + 1, sorted.length - 1);
        return sorted[below] + (rank - below) * (sorted[above] - sorted[below]);
    }
}
