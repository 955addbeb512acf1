package net.geneticreanimation.sim;

import net.geneticreanimation.creature.Pose;

/**
 * What one picture of a replay shows: the worm's pose after {@code step} physics steps, the
 * fitness so far, and, once the life span is over, the fitness the genome was recorded with.
 * Immutable.
 *
 * @param caption         what is replayed, e.g. "generation 3, best"
 * @param pose            the worm after {@code step} steps
 * @param startXPx        x of the tracked segment at step 0, where the distance scale starts
 * @param step            physics steps taken, from 0
 * @param lifespan        steps in a whole life
 * @param fitness         the fitness so far (the final fitness once finished)
 * @param failed          whether the simulation broke (it then stops early)
 * @param finished        whether the life is over: all steps taken, or failed
 * @param recordedFitness the fitness the file or run recorded, NaN if none
 * @param metresPerPixel  the run's scale, for the metre bar
 * @param brain           the brain after {@code step} steps ({@link BrainReading#NONE} if not recorded)
 */
public record ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                          boolean failed, boolean finished, double recordedFitness, double metresPerPixel,
                          BrainReading brain) {
    /** A frame without a brain reading. */
    public ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                       boolean failed, boolean finished, double recordedFitness, double metresPerPixel) {
        this(caption, pose, startXPx, step, lifespan, fitness, failed, finished, recordedFitness, metresPerPixel,
                BrainReading.NONE);
    }

    /** Whether the finished replay gave exactly the recorded fitness. */
    public boolean matchesRecord() {
        return finished && Double.compare(fitness, recordedFitness) == 0;
    }
}
