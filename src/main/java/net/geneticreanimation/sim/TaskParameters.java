package net.geneticreanimation.sim;

import net.geneticreanimation.base.Parameter;

/**
 * The task settings' declarations (key, range, default, help), beside {@link Task}, whose
 * values they choose; {@link PhysicsSettings} holds and checks them with the rest of a world.
 */
public final class TaskParameters {
    /** The longest follow period, steps: the longest life. */
    public static final int MAX_FOLLOW_PERIOD = 10_000_000;
    public static final Parameter TASK = Parameter.typed("task", "distance", "TASK",
            "What a life's fitness measures: " + Task.described() + " (docs/model.md).");
    public static final Parameter FOLLOW_PERIOD = Parameter.whole("follow-period", 1, MAX_FOLLOW_PERIOD,
            Integer.toString(Task.DEFAULT_FOLLOW_PERIOD), "STEPS",
            "task=follow only: steps between moves of the target to a seeded side.");
    public static final Parameter FOLLOW_SEED = Parameter.typed("follow-seed", Long.toString(Task.FOLLOW_SEED), "SEED",
            "task=follow only: the seed of the targets' sides and distances, the same for every life of a run unless"
            + " follow-varies=generation (another seed re-scores a follower on targets it did not evolve on).");
    public static final Parameter FOLLOW_VARIES = Parameter.typed("follow-varies", "never", "WHEN",
            "task=follow only: whether each generation gets its own targets: never (those of follow-seed, every"
            + " generation) or generation (those of a seed drawn from follow-seed and the generation's number).");

    private TaskParameters() {
    }
}
