package net.geneticreanimation.bench;

import java.util.List;
import java.util.Objects;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.sim.PhysicsSettings;

/**
 * What one benchmark run measures and how often. Immutable; validated.
 *
 * @param physics          the physics every measurement uses
 * @param blueprint        the animal measured (its body, sensors and brain)
 * @param ga               the genetic algorithm of the generation measurements (its population is the default one)
 * @param lifespan         steps per evaluation in the evaluation and default-generation measurements
 * @param genomes          the genomes the evaluation measurements evaluate in each round
 * @param seed             seed of the evolution runs whose generations are timed
 * @param warmups          unmeasured rounds before measuring, so the JIT has compiled the hot code
 * @param repetitions      measured rounds; figures are medians over them
 * @param threads          threads of the "all cores" measurements
 * @param scalingLifespan  steps per evaluation when comparing population sizes
 * @param scalingPopulations the population sizes compared
 */
public record BenchSettings(PhysicsSettings physics, Blueprint blueprint, GaSettings ga, int lifespan, List<Genome> genomes, long seed,
                            int warmups, int repetitions, int threads, int scalingLifespan,
                            List<Integer> scalingPopulations) {
    /** The population sizes whose generation times show that cost grows linearly. */
    public static final List<Integer> DEFAULT_SCALING_POPULATIONS = List.of(10, 100, 1000);

    public BenchSettings {
        Objects.requireNonNull(physics, "physics");
        Objects.requireNonNull(blueprint, "blueprint");
        Objects.requireNonNull(ga, "ga");
        requireAtLeast("life span", lifespan, 1);
        genomes = List.copyOf(genomes);
        if (genomes.isEmpty()) {
            throw new IllegalArgumentException("the benchmark needs at least one genome");
        }
        requireAtLeast("warm-up rounds", warmups, 0);
        requireAtLeast("repetitions", repetitions, 1);
        requireAtLeast("threads", threads, 1);
        requireAtLeast("scaling life span", scalingLifespan, 1);
        scalingPopulations = List.copyOf(scalingPopulations);
        for (int population : scalingPopulations) {
            requireAtLeast("population", population, 2);
        }
    }

    private static void requireAtLeast(String name, int value, int min) {
        if (value < min) {
            throw new IllegalArgumentException(name + " must be at least " + min + ", was " + value);
        }
    }
}
