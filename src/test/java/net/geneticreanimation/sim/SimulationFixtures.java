package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;

/** Shared inputs of the simulation tests: the default physics and seeded random genomes. */
final class SimulationFixtures {
    static final PhysicsSettings PHYSICS = RunConfig.defaults().physics();

    private SimulationFixtures() {
    }

    static List<Genome> randomGenomes(int count, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        List<Genome> genomes = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            genomes.add(Genome.random(Blueprint.ORIGINAL.genomeLength(), random));
        }
        return genomes;
    }
}
