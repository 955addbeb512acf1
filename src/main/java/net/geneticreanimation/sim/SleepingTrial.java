package net.geneticreanimation.sim;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * A {@link Trial} of the original worm with jbox2d's sleeping turned back on, which evolution never uses (see
 * {@link World}): it exists so that a benchmark can measure what keeping sleeping off costs
 * and how much sleeping would change fitness. Stateless; thread-safe.
 */
public final class SleepingTrial {
    private SleepingTrial() {
    }

    /** Runs a whole life span with sleeping allowed and scores it. */
    public static Score evaluate(Genome genome, PhysicsSettings settings, int lifespan) {
        Trial trial = new Trial(genome, settings, Blueprint.ORIGINAL);
        trial.world().physics().setAllowSleep(true);
        trial.advance(lifespan);
        return trial.score();
    }
}
