package net.geneticreanimation.sim;

import net.geneticreanimation.creature.JointKind;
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
 * @param effectors       what joins the segments and what the ground feels like, for drawing them
 */
public record ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                          boolean failed, boolean finished, double recordedFitness, double metresPerPixel,
                          BrainReading brain, Effectors effectors) {
    /**
     * What a picture needs to know of the worm's effectors: its joint (muscles are drawn as
     * muscles, the other joints as pins) and its bristles' ratio (drawn under the segments that
     * touch the ground when it is not 1).
     */
    public record Effectors(JointKind joint, double setae) {
        /** The original's: the rod and spring, the same friction every way. */
        public static final Effectors ORIGINAL = new Effectors(JointKind.ORIGINAL, 1);

        /** Those of a world of {@code physics}. */
        public static Effectors of(PhysicsSettings physics) {
            return new Effectors(physics.joint(), physics.setae());
        }

        /** Whether the worm has bristles: friction differs tail-wards and head-wards. */
        public boolean bristles() {
            return setae != 1;
        }
    }

    /** A frame of the original's effectors. */
    public ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                       boolean failed, boolean finished, double recordedFitness, double metresPerPixel,
                       BrainReading brain) {
        this(caption, pose, startXPx, step, lifespan, fitness, failed, finished, recordedFitness, metresPerPixel,
                brain, Effectors.ORIGINAL);
    }

    /** A frame of the original's effectors without a brain reading. */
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
