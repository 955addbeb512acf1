package net.geneticreanimation.testing;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;

/** Short real runs (small population, short life span) for tests that need a run folder. */
public final class SmallRuns {
    public static final String VERSION = "test";

    private SmallRuns() {
    }

    /** The built-in settings with a small population and a short life span. */
    public static RunConfig config(int generations, int population, int lifespan, long seed) {
        RunConfig defaults = RunConfig.defaults();
        GaSettings ga = defaults.ga();
        return new RunConfig(generations, seed, lifespan,
                new GaSettings(population, ga.crossoverRate(), 0.2, ga.tournamentSize(), ga.eliteCount()),
                defaults.physics(), Blueprint.ORIGINAL);
    }

    /** Runs {@code config} from start to end into a new folder {@code directory}. */
    public static Path run(RunConfig config, Path directory) {
        return run(config, directory, null);
    }

    /** Runs {@code config} from {@code start} (null: random) into a new folder {@code directory}. */
    public static Path run(RunConfig config, Path directory, List<Genome> start) {
        try {
            String startText = start == null ? null
                    : PopulationFile.format(start.stream().map(g -> new Individual(g, Score.of(0))).toList());
            RunFolder folder = RunFolder.create(directory, config, VERSION, startText);
            new EvolutionRun(RunStart.fresh(config, folder, start), 1).evolve(new EvolutionRun.Observer() {
            });
            return directory;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InputFileException e) {
            throw new IllegalStateException("a new run reads no run files", e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }
}
