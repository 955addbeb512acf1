package net.geneticreanimation.sim;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * How an evaluation simulates one genome's life and scores it. Every implementation runs a
 * {@link Trial} to the end and returns its score, so the score is always exactly
 * {@link Trial#evaluate}'s; one may also keep what it saw on the way (a viewer keeps every
 * pose, so that it can show the newest generation without simulating it again). Must be
 * thread-safe: an evaluator calls it from several threads at once.
 */
@FunctionalInterface
public interface Life {
    /**
     * Simulates {@code genome}'s whole life and scores it.
     *
     * @throws InterruptedException if the thread is interrupted (the evaluation is abandoned)
     */
    Score live(Genome genome) throws InterruptedException;

    /** The plain life: {@link Trial#evaluate}, keeping nothing. */
    static Life of(PhysicsSettings settings, Blueprint blueprint, int lifespan) {
        if (lifespan < 1) {
            throw new IllegalArgumentException("life span must be at least 1 step, was " + lifespan);
        }
        return genome -> Trial.evaluate(genome, settings, blueprint, lifespan);
    }
}
