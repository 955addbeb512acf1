package net.geneticreanimation.bench;

import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.Arena;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;

/**
 * A {@link Trial} with jbox2d's sleeping turned back on, which evolution
 * never uses (see {@link Arena}): it exists so that a benchmark can measure what keeping sleeping off costs
 * and how much sleeping would change fitness. Stateless; thread-safe.
 */
public final class SleepingTrial {
    private SleepingTrial() {
    }

    /** Runs a whole life span with sleeping allowed and scores it. */
    public static Score evaluate(Genome genome, PhysicsSettings settings, Blueprint blueprint, int lifespan) {
        Arena arena = new Arena(settings);
        arena.world().setAllowSleep(true);
        Trial trial = new Trial(genome, arena, blueprint);
        trial.advance(lifespan);
        return trial.score();
    }
}
