package net.geneticreanimation.run;

import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;

/**
 * Where an {@link EvolutionRun} begins: a new folder and the population of its generation 0,
 * or the saved run a {@link ResumePoint} continues. Immutable, but a saved start's folder is the
 * one its run records into: give it to one run, and read the folder again for the next.
 */
public sealed interface RunStart permits RunStart.Fresh, RunStart.Saved {
    /** The settings of the run. */
    RunConfig config();

    /** The folder the run records into. */
    RunFolder folder();

    /** A new run into {@code folder}, just created for {@code config}, from the seed's random population. */
    static RunStart fresh(RunConfig config, RunFolder folder) {
        return new Fresh(config, folder, Optional.empty());
    }

    /**
     * A new run into {@code folder}, just created for {@code config}, whose generation 0 is
     * {@code population} (null: the seed's random population).
     */
    static RunStart fresh(RunConfig config, RunFolder folder, List<Genome> population) {
        return new Fresh(config, folder, Optional.ofNullable(population));
    }

    /** The run saved in {@code point}, continued with its own settings into its own folder. */
    static RunStart saved(ResumePoint point) {
        return new Saved(point);
    }

    /** A new run; {@code population} is generation 0's, or empty for the seed's random one. */
    record Fresh(RunConfig config, RunFolder folder, Optional<List<Genome>> population) implements RunStart {
        public Fresh {
            population = population.map(List::copyOf);
        }
    }

    /** A run read back from its folder. */
    record Saved(ResumePoint point) implements RunStart {
        @Override
        public RunConfig config() {
            return point.config();
        }

        @Override
        public RunFolder folder() {
            return point.folder();
        }
    }
}
