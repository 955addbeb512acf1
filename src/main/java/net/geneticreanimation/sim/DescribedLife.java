package net.geneticreanimation.sim;

import java.util.List;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Behaviour;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;

/**
 * A life that is scored and described: the {@link Trial} run step by step with its {@link Gait}
 * observing each pose, the score exactly {@link Trial#evaluate}'s, and the {@link Descriptor}s'
 * values read from the gait's measures at the end (of the steps lived, for a simulation that
 * broke). Thread-safe: each call has its own world.
 *
 * @param descriptors what to measure, in order; none gives {@link Behaviour#NONE}
 */
public record DescribedLife(PhysicsSettings physics, Blueprint blueprint, int lifespan, List<Descriptor> descriptors) {
    public DescribedLife {
        if (lifespan < 1) {
            throw new IllegalArgumentException("life span must be at least 1 step, was " + lifespan);
        }
        descriptors = List.copyOf(descriptors);
    }

    /** Simulates {@code genome}'s whole life: its score and its behaviour. */
    public Individual live(Genome genome) throws InterruptedException {
        if (descriptors.isEmpty()) {
            return new Individual(genome, Trial.evaluate(genome, physics, blueprint, lifespan));
        }
        Trial trial = new Trial(genome, physics, blueprint);
        Gait gait = new Gait(trial.blueprint().body(), blueprint.body(), physics.joint(), physics.habitat().terrain());
        while (trial.steps() < lifespan && trial.advance(1) == 1) {
            gait.observe(trial.pose());
            if ((trial.steps() & 1023) == 0 && Thread.currentThread().isInterrupted()) {
                throw new InterruptedException("stopped in a life");
            }
        }
        Score score = trial.score();
        return new Individual(genome, score, new Behaviour(Descriptor.values(descriptors, gait)));
    }
}
