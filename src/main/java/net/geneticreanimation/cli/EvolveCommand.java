package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.CreatureCard;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.render.BestGifRecorder;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;
import net.geneticreanimation.run.SeededPopulation;
import net.geneticreanimation.sim.ReplayTrack;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code evolve}: headless batch evolution into a run folder. */
@Command(name = "evolve",
        description = {"Evolve animals (the worm, or the body of --body) headless and write the run folder: generation-<g>.txt (the original's "
                + "population format), best-<g>.txt, stats.csv and run.properties.",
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

    @Option(names = "--from-card", paramLabel = "FILE.creature",
            description = "Start from a creature card: its genome first, the seed's random population filling the "
                    + "rest; the card's settings are the run's, and --config and the settings options given override "
                    + "them (none may change its genome's length). See docs/cards.md.")
    Path fromCard;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Run folder to write: a new or empty folder (default: a new folder under runs/, or, installed, under the user's runs folder that the examples command names).")
    Path out;

    @Option(names = "--resume", paramLabel = "DIR",
            description = "Continue the run in DIR from its last complete generation, with the settings of its "
                    + "run.properties; the folder ends up byte-identical to a run that never stopped.")
    Path resume;

    @Option(names = "--record", description = "Also write each generation's best as a looping animated GIF, best-<g>.gif, into the run folder.")
    boolean record;

    @Override
    public Integer call() throws Exception {
        int threadCount = threads.count();
        if (resume != null) {
            return resume(threadCount);
        }
        if (from != null && fromCard != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--from and --from-card both name a start;"
                    + " give one");
        }
        CreatureCard card = fromCard == null ? null : CreatureCard.read(fromCard);
        RunConfig config = card == null ? settings.resolve(SettingsFile.defaults()) : cardConfig(card);
        refuseRecordingTooLong(config);
        if (out != null && out.toString().isEmpty()) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--out: the path is empty; name a folder");
        }
        List<Genome> start = null;
        byte[] startBytes = null;
        if (from != null) {
            // Read once (a pipe cannot be read twice); the folder keeps these very bytes.
            PopulationFile.Contents contents = PopulationFile.readKeepingBytes(from, config);
            config = withPopulationOf(config, contents.entries().size());
            start = contents.entries().stream().map(PopulationFile.Entry::genome).toList();
            startBytes = contents.bytes();
        }
        if (card != null) {
            start = SeededPopulation.of(config, List.of(card.genome()));
            List<Individual> individuals = start.stream().map(g -> new Individual(g, Score.of(0))).toList();
            startBytes = PopulationFile.format(individuals, config.blueprint().bodyGenes())
                    .getBytes(java.nio.charset.StandardCharsets.UTF_8);
        }
        PrintWriter console = spec.commandLine().getOut();
        Path folderPath = out != null ? out : RunFolder.newDefaultPath(config.seed(), java.time.LocalDateTime.now());
        RunFolder folder = RunFolder.create(folderPath, config, Version.current(), startBytes);
        console.printf(Locale.ROOT, "Evolving %d generations of %d %s (seed %d, %d thread%s) into %s%n",
                config.generations(), config.ga().populationSize(), config.blueprint().body().plural(), config.seed(),
                threadCount,
                threadCount == 1 ? "" : "s", folder.directory());
        GenerationReport report = new GenerationReport(console, spec.commandLine().getErr(), config, record);
        EvolutionRun run = new EvolutionRun(RunStart.fresh(config, folder, start), threadCount);
        EvolutionRun.Observer observer = observer(config, folder, report);
        return watch(folder, report, () -> run.evolve(observer));
    }

    /**
     * The settings of a run from {@code card}: the card's, overridden by --config and the options
     * given, which must leave its genome's length as it is.
     */
    private RunConfig cardConfig(CreatureCard card) throws InputFileException, InvalidSettingException {
        RunConfig config = settings.resolve(card.config().toSettingValues(fromCard.toString()));
        if (config.genomeLength() != card.genome().length()) {
            throw new InputFileException(fromCard, 0, "its genome has " + card.genome().length() + " genes, but "
                    + "the settings given with it need " + config.genomeLength() + " (" + config.brainSettings()
                    + "): options that change the body or the brain do not apply to a card");
        }
        return config;
    }

    private int resume(int threadCount) throws Exception {
        List<String> conflicting = new ArrayList<>();
        if (from != null) {
            conflicting.add("--from");
        }
        if (fromCard != null) {
            conflicting.add("--from-card");
        }
        if (out != null) {
            conflicting.add("--out");
        }
        settings.refuseWithResume(conflicting);
        ResumePoint point = ResumePoint.read(resume);
        PrintWriter console = spec.commandLine().getOut();
        RunConfig config = point.config();
        refuseRecordingTooLong(config);
        if (point.statsRebuilt()) {
            console.printf(Locale.ROOT, "Note: %s was missing; rebuilt from generation files 0..%d, which hold every"
                    + " fitness.%n", RunFolder.STATS, point.nextGeneration() - 1);
        }
        if (point.finished()) {
            console.printf(Locale.ROOT, "The run in %s is already complete (%d generations).%n", resume,
                    config.generations());
        } else {
            console.printf(Locale.ROOT, "Resuming %s at generation %d of %d (seed %d, %d thread%s)%n", resume,
                    point.nextGeneration(), config.generations(), config.seed(), threadCount,
                    threadCount == 1 ? "" : "s");
        }
        if (!point.version().equals(Version.current())) {
            console.printf(Locale.ROOT, "Note: version %s began this run and this is version %s; if the "
                    + "simulation changed between them, the generations from now on differ from what %1$s "
                    + "would make.%n",
                    point.version().isEmpty() ? "(unknown)" : point.version(), Version.current());
        }
        GenerationReport report = new GenerationReport(console, spec.commandLine().getErr(), config, record);
        report.resumingAfter(point.nextGeneration() - 1);
        EvolutionRun run = new EvolutionRun(RunStart.saved(point), threadCount);
        return watch(point.folder(), report, () -> run.evolve(observer(config, point.folder(), report)));
    }

    private void refuseRecordingTooLong(RunConfig config) {
        if (record && !ReplayTrack.holds(config.lifespan())) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--record: "
                    + ReplayTrack.tooLong(config.lifespan(), "record"));
        }
    }

    /** The report, and with --record a GIF of each generation's best as well. */
    private EvolutionRun.Observer observer(RunConfig config, RunFolder folder, GenerationReport report) {
        return record ? new BestGifRecorder(config, folder, report) : report;
    }

    /** A run to carry out: a fresh one or a resumed one. */
    private interface RunSteps {
        Generation run() throws IOException, InterruptedException, InputFileException;
    }

    /**
     * Carries out a run so that Ctrl-C stops it cleanly (exit 130, with how to resume) and a
     * failed write says which generations are safe and how to go on once the disk has room.
     */
    @SuppressWarnings("try") // the signal handler is needed for its scope only, never named in it
    private int watch(RunFolder folder, GenerationReport report, RunSteps steps)
            throws IOException, InputFileException {
        try (StopOnSignal stop = new StopOnSignal()) {
            try {
                report.finished(folder, steps.run());
                return ExitCode.OK;
            } catch (InterruptedException e) {
                report.stopped(folder);
                return ExitCode.INTERRUPTED;
            } catch (RunClaim.Busy e) {
                throw e;
            } catch (IOException e) {
                if (stop.signalled()) {
                    // A write cut off by the stop. Said here: once this scope closes, the JVM may end.
                    report.stopped(folder);
                    return ExitCode.INTERRUPTED;
                }
                throw new IOException(e.getMessage() + "; " + report.safeSoFar(folder)
                        + "; once it can be written, continue with: " + report.resumeCommand(folder), e);
            }
        }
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
        return config.withPopulation(size);
    }

}
