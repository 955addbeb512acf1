package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import net.geneticreanimation.creature.Worm;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.gui.BestGifRecorder;
import net.geneticreanimation.gui.ReplayTrack;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.run.EvolutionRun;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code evolve}: headless batch evolution into a run folder. */
@Command(name = "evolve", mixinStandardHelpOptions = true, versionProvider = Version.class,
        defaultValueProvider = SettingsOptions.Defaults.class,
        description = {"Evolve worms headless and write the run folder: generation-<g>.txt (the original's",
                "population format), best-<g>.txt, stats.csv and run.properties.",
                "The same seed and settings give byte-identical files for any --threads."})
public final class EvolveCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Mixin
    SettingsOptions settings;

    @Mixin
    ThreadsOption threads;

    @Option(names = "--from", paramLabel = "FILE",
            description = "Start from a saved population file (ours or the original program's) instead of a random one.")
    Path from;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Run folder to write (default: a new folder under runs/).")
    Path out;

    @Option(names = "--record", description = "Also write each generation's best as a looping animated GIF, best-<g>.gif, into the run folder.")
    boolean record;

    @Override
    public Integer call() throws Exception {
        int threadCount = threads.count();
        RunConfig config = settings.resolve(SettingsFile.defaults());
        if (record && config.lifespan() > ReplayTrack.MAX_STEPS) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--record: a life span of "
                    + config.lifespan() + " steps is too long to record; at most " + ReplayTrack.MAX_STEPS);
        }
        List<Genome> start = null;
        String startText = null;
        if (from != null) {
            List<PopulationFile.Entry> entries = PopulationFile.read(from, Worm.GENOME_LENGTH);
            config = withPopulationOf(config, entries.size());
            start = entries.stream().map(PopulationFile.Entry::genome).toList();
            startText = Files.readString(from, java.nio.charset.StandardCharsets.ISO_8859_1);
        }
        PrintWriter console = spec.commandLine().getOut();
        Path folderPath = out != null ? out : RunFolder.newDefaultPath(config.seed());
        RunFolder folder = RunFolder.create(folderPath, config, Version.current());
        if (startText != null) {
            folder.recordInitialPopulation(startText);
        }
        console.printf("Evolving %d generations of %d worms (seed %d, %d thread%s) into %s%n",
                config.generations(), config.ga().populationSize(), config.seed(), threadCount,
                threadCount == 1 ? "" : "s", folder.directory());
        GenerationReport report = new GenerationReport(console, spec.commandLine().getErr(), config);
        EvolutionRun.Observer observer = record ? new BestGifRecorder(config, folder, report) : report;
        Generation last;
        try {
            last = new EvolutionRun(config, folder, threadCount).execute(start, observer);
        } catch (UncheckedIOException e) {
            throw e.getCause();
        }
        report.finished(folder, last);
        return Main.OK;
    }

    /** The config with the population size of a starting file, unless --population says otherwise. */
    private RunConfig withPopulationOf(RunConfig config, int size) throws InputFileException {
        if (settings.given(Setting.POPULATION) && config.ga().populationSize() != size) {
            throw new InputFileException(from, 0, "holds " + size + " individuals but --population is "
                    + config.ga().populationSize());
        }
        if (size < 2) {
            throw new InputFileException(from, 0, "holds " + size + " individual; a population needs at least 2");
        }
        GaSettings ga = config.ga();
        int elite = Math.min(ga.eliteCount(), size);
        return new RunConfig(config.generations(), config.seed(), config.lifespan(),
                new GaSettings(size, ga.crossoverRate(), ga.mutationRate(), ga.tournamentSize(), elite),
                config.physics());
    }

}
