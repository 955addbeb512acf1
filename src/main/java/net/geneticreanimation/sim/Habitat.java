package net.geneticreanimation.sim;

import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.creature.Medium;
import net.geneticreanimation.creature.Terrain;

/**
 * The world around the animal: the ground's shape, whether it is drawn anew each generation,
 * and what the animal moves through. {@link #ORIGINAL} is the original's: flat ground, in air.
 * Immutable and thread-safe.
 *
 * @param terrain the ground
 * @param varies  whether each generation gets its own drawing of the terrain's generators
 * @param medium  air or water
 * @param drag    water's viscous drag, kg/(px s): the force on a face per px/s of its speed into the water and per px of its length
 */
public record Habitat(Terrain terrain, Varies varies, Medium medium, double drag) {
    public static final double DEFAULT_DRAG = 0.1;
    public static final Parameter TERRAIN_VARIES = Parameter.typed("terrain-varies", "never", "WHEN",
            "Whether each generation gets its own ground: " + Varies.described()
            + "; only the terrain's random generators (hills, rough) change.");
    public static final Parameter MEDIUM = Parameter.typed("medium", "air", "MEDIUM",
            "What the animal moves through: " + Medium.described() + " (docs/terrains.md).");
    public static final Parameter DRAG = Parameter.decimal("drag", 0, Medium.MAX_DRAG, Double.toString(DEFAULT_DRAG),
            "KG_PER_PX_S", "Water's viscous drag (medium=water): the force on a part's face per px/s of its speed into"
            + " the water and per px of its length.");
    public static final Habitat ORIGINAL = new Habitat(Terrain.FLAT, Varies.NEVER, Medium.AIR, DEFAULT_DRAG);

    public Habitat {
        Objects.requireNonNull(terrain, "terrain");
        Objects.requireNonNull(varies, "varies");
        Objects.requireNonNull(medium, "medium");
        DRAG.check(drag);
    }

    /** The {@code terrain-varies} setting's values. */
    public enum Varies implements Keyed {
        NEVER("never", "the terrain as its file draws it, every generation"),
        GENERATION("generation", "a new drawing of its generators each generation, from the run's seed");

        public static final List<Varies> ALL = List.of(values());
        private final String key;
        private final String description;

        Varies(String key, String description) {
            this.key = key;
            this.description = description;
        }

        @Override
        public String key() {
            return key;
        }

        public String description() {
            return description;
        }

        public static String described() {
            return Keyed.described(ALL, Varies::description, " or ");
        }
    }

    /**
     * The habitat generation {@code generation} of a run of seed {@code runSeed} lives in: itself
     * when the terrain never varies; else the terrain drawn with a seed of its own for that
     * generation (mixed from the run's seed and the number, as {@code RunRandom} splits its
     * generators), no longer varying, so a genome's own world can be written down and replayed.
     */
    public Habitat inGeneration(long runSeed, int generation) {
        if (varies == Varies.NEVER) {
            return this;
        }
        return new Habitat(terrain.reseeded(seedOfGeneration(runSeed, 0x7e77a1b5c0ffee00L, generation)), Varies.NEVER,
                medium, drag);
    }

    /**
     * The seed of generation {@code generation}'s world drawn from {@code base}: one recipe for
     * everything that varies by generation, each with its own {@code salt} so that two of them
     * drawn from the same base differ.
     */
    static long seedOfGeneration(long base, long salt, int generation) {
        long seed = new SplittableRandom(base ^ salt).split().nextLong() + generation;
        return new SplittableRandom(seed).nextLong();
    }
}
