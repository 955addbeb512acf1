package net.geneticreanimation.sim;

import java.util.Objects;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Pose;

/**
 * What one picture of a replay shows: the animal's pose after {@code step} physics steps, the
 * fitness so far, and, once the life span is over, the fitness the genome was recorded with.
 * Immutable.
 *
 * @param caption         what is replayed, e.g. "generation 3, best"
 * @param pose            the animal after {@code step} steps
 * @param startXPx        x of the tracked part at step 0, where the distance scale starts
 * @param step            physics steps taken, from 0
 * @param lifespan        steps in a whole life
 * @param fitness         the fitness so far (the final fitness once finished)
 * @param failed          whether the simulation broke (it then stops early)
 * @param finished        whether the life is over: all steps taken, or failed
 * @param recordedFitness the fitness the file or run recorded, NaN if none
 * @param metresPerPixel  the run's scale, for the metre bar
 * @param brain           the brain after {@code step} steps ({@link BrainReading#NONE} if not recorded)
 * @param effectors       what joins the parts and what the ground feels like, for drawing them
 * @param body            the body {@code pose} is of: its parts' sizes, its joints, its tracked part
 * @param targetXPx       where the task's target is, px along x (the follow task's), or NaN if it has none
 */
public record ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                          boolean failed, boolean finished, double recordedFitness, double metresPerPixel,
                          BrainReading brain, Effectors effectors, BodyDefinition body, double targetXPx) {
    public ReplayFrame {
        Objects.requireNonNull(body, "body");
        if (body.partCount() != pose.parts()) {
            throw new IllegalArgumentException("the pose has " + pose.parts() + " parts, the body " + body.partCount());
        }
    }

    /** A frame of a task without a target. */
    public ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                       boolean failed, boolean finished, double recordedFitness, double metresPerPixel,
                       BrainReading brain, Effectors effectors, BodyDefinition body) {
        this(caption, pose, startXPx, step, lifespan, fitness, failed, finished, recordedFitness, metresPerPixel,
                brain, effectors, body, Double.NaN);
    }

    /**
     * What a picture needs to know of the animal's effectors: the run's joint, the drive of every
     * joint without one of its own (muscles are drawn as muscles, the other joints as pins), and
     * its bristles' ratio (drawn under the parts that touch the ground when it is not 1), and the
     * task the fitness is of (a jump's height is marked).
     */
    public record Effectors(JointKind joint, double setae, Habitat habitat, Task task) {
        /** The original's: the rod and spring, the same friction every way, on flat ground in air. */
        public static final Effectors ORIGINAL = new Effectors(JointKind.ORIGINAL, 1);

        public Effectors {
            Objects.requireNonNull(habitat, "habitat");
            Objects.requireNonNull(task, "task");
        }

        /** Effectors in {@code habitat}, of a life scored by distance. */
        public Effectors(JointKind joint, double setae, Habitat habitat) {
            this(joint, setae, habitat, Task.DISTANCE);
        }

        /** Effectors on the original's flat ground, in air. */
        public Effectors(JointKind joint, double setae) {
            this(joint, setae, Habitat.ORIGINAL);
        }

        /** Those of {@code blueprint}'s animals (its joint drives them) in a world of {@code physics}. */
        public static Effectors of(Blueprint blueprint, PhysicsSettings physics) {
            return new Effectors(blueprint.joint(), physics.setae(), physics.habitat(), physics.task());
        }

        /** Whether the animal has bristles: friction differs tail-wards and head-wards. */
        public boolean bristles() {
            return setae != 1;
        }
    }

    /**
     * A frame of a worm, the {@link BodyDefinition#chain} of as many segments as {@code pose}
     * has parts (2 to 12).
     */
    public ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                       boolean failed, boolean finished, double recordedFitness, double metresPerPixel,
                       BrainReading brain, Effectors effectors) {
        this(caption, pose, startXPx, step, lifespan, fitness, failed, finished, recordedFitness, metresPerPixel,
                brain, effectors, BodyDefinition.chain(pose.parts()));
    }

    /** A frame of a worm (as above) with the original's effectors. */
    public ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                       boolean failed, boolean finished, double recordedFitness, double metresPerPixel,
                       BrainReading brain) {
        this(caption, pose, startXPx, step, lifespan, fitness, failed, finished, recordedFitness, metresPerPixel,
                brain, Effectors.ORIGINAL);
    }

    /** A frame of a worm (as above) with the original's effectors, without a brain reading. */
    public ReplayFrame(String caption, Pose pose, double startXPx, int step, int lifespan, double fitness,
                       boolean failed, boolean finished, double recordedFitness, double metresPerPixel) {
        this(caption, pose, startXPx, step, lifespan, fitness, failed, finished, recordedFitness, metresPerPixel,
                BrainReading.NONE);
    }

    /** Joint j's drive: its own, or the run's ({@link Blueprint#driveOf}). */
    public JointKind driveOf(int j) {
        return body.driveOf(j, effectors.joint());
    }

    /** Whether the finished replay gave exactly the recorded fitness. */
    public boolean matchesRecord() {
        return finished && Double.compare(fitness, recordedFitness) == 0;
    }
}
