package net.geneticreanimation.experiment;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.sim.Motion;

/**
 * Reads what has finished of an experiment: for every arm, its runs that hold all their
 * generations. Runs not started or cut short are left out (and counted as such); a folder of
 * other settings is refused. Stateless and thread-safe.
 */
public final class ExperimentResults {
    private ExperimentResults() {
    }

    /**
     * The finished runs of every arm of {@code experiment} under {@code out}, arm by arm in file
     * order, seed by seed.
     *
     * @throws InputFileException if a run folder is damaged, of other settings, or its final
     *                            best does not replay to its recorded fitness
     */
    public static List<ArmResult> read(Experiment experiment, Path out) throws InputFileException,
            InvalidSettingException {
        List<ArmResult> arms = new ArrayList<>();
        for (Arm arm : experiment.arms()) {
            List<RunResult> runs = new ArrayList<>();
            for (long seed : experiment.seeds().list()) {
                Experiment.Task task = new Experiment.Task(arm, seed);
                RunResult run = readRun(experiment, task, task.folder(out));
                if (run != null) {
                    runs.add(run);
                }
            }
            arms.add(new ArmResult(arm, runs, experiment.seeds().count()));
        }
        return List.copyOf(arms);
    }

    /** The run in {@code folder} if it is finished; null if it is absent or not finished. */
    private static RunResult readRun(Experiment experiment, Experiment.Task task, Path folder)
            throws InputFileException, InvalidSettingException {
        if (!Files.exists(folder.resolve(RunFolder.SETTINGS))) {
            return null;
        }
        RunConfig config = ResumePoint.settings(folder);
        if (!config.equals(experiment.config(task))) {
            throw new InputFileException(folder.resolve(RunFolder.SETTINGS), 0, "holds a run of other settings than"
                    + " arm '" + task.arm().name() + "' with seed " + task.seed() + " of " + experiment.file());
        }
        List<StatsFile.Row> rows = StatsFile.read(folder.resolve(RunFolder.STATS), config);
        if (rows.size() < config.generations()) {
            return null;
        }
        Path best = folder.resolve(RunFolder.bestFileName(config.generations() - 1));
        Motion motion = replayBest(best, config);
        BodyDefinition body = config.blueprint().expressedIn(PopulationFile.read(best, config).get(0).genome().genes())
                .body();
        return new RunResult(task, rows, motion.gait(), body);
    }

    /**
     * How the genome of a best file ({@code best-<g>.txt} of a run of {@code config}) moved,
     * replayed, checking that it reproduces its recorded fitness.
     *
     * @throws InputFileException if the file cannot be read, or the replay scores otherwise
     */
    public static Motion replayBest(Path file, RunConfig config) throws InputFileException {
        PopulationFile.Entry entry = PopulationFile.read(file, config).get(0);
        // A run whose terrain varies evaluated generation g's best on generation g's terrain.
        int generation = file.getFileName() == null ? -1 : RunFolder.generationOf(file.getFileName().toString());
        RunConfig own = generation >= 0 ? config.inGeneration(generation) : config;
        Motion motion = Motion.of(entry.genome(), own.physics(), own.blueprint(), own.lifespan());
        if (Double.compare(motion.fitness(), entry.recordedFitness()) != 0) {
            throw new InputFileException(file, 0, "replays to fitness " + motion.fitness() + ", not the "
                    + "recorded " + entry.recordedFitness() + "; was the run made by another version of the model?");
        }
        return motion;
    }
}
