package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.experiment.EvolutionComparison;
import net.geneticreanimation.experiment.ExperimentResults;
import net.geneticreanimation.experiment.OriginalEvolution;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.Installation;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.StatsFile;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code compare-original}: how runs here evolve next to the 2009 program's measured evolution. */
@Command(name = "compare-original",
        description = {"Compare the evolution of run folders (for example evolve --seed S --generations 20 for "
                + "S = 1..24) with the 2009 program's, measured over its seeds: the best fitness of chosen "
                + "generations (median and interquartile range of each side), the two-sided Mann-Whitney U test "
                + "and the Vargha-Delaney A of the runs here against the original's, and how many final bests "
                + "roll (replayed; each must reproduce its recorded fitness). Prints a Markdown table; writes "
                + "nothing. The figures measured with it are in docs/results.md.",
                "The runs must be of the worm (not another or an evolving body), differ in their seed only, and "
                        + "each be named once; every compared generation's best must be the one its stats.csv "
                        + "records. The first line names the settings in which they differ from the 2009 program's."})
public final class CompareOriginalCommand implements Callable<Integer> {
    static final Path DEFAULT_ORIGINAL = Path.of("reference", "original-evolution");

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Parameters(paramLabel = "RUN_FOLDER", arity = "1..*", description = "Run folders, one per seed.")
    List<Path> folders;

    @Option(names = "--original", paramLabel = "DIR", description = "The 2009 program's evolution: seed-S/stats.csv "
            + "folders (default: the installation's reference/original-evolution, as the examples command names it).")
    Path original = Installation.current().examples().map(folder -> folder.resolve(DEFAULT_ORIGINAL))
            .orElse(DEFAULT_ORIGINAL);

    @Option(names = "--generations", paramLabel = "G,G...", split = ",", description = "Generations to compare "
            + "(default: 0,4,9,19); the last is the final one, whose bests are replayed for their gait.")
    List<Integer> generations = List.of(0, 4, 9, 19);

    @Override
    public Integer call() throws InputFileException, InvalidSettingException {
        List<Integer> compared = generations.stream().sorted().distinct().toList();
        if (compared.get(0) < 0) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--generations must be 0 or more, was "
                    + compared.get(0));
        }
        int last = compared.get(compared.size() - 1);
        OriginalEvolution theirs = OriginalEvolution.read(original);
        if (theirs.generations() <= last) {
            throw new InputFileException(original, 0, "holds " + theirs.generations() + " generations per seed; "
                    + "generation " + last + " is not among them");
        }
        List<double[]> ours = new ArrayList<>();
        int rolling = 0;
        RunConfig first = null;
        for (int i = 0; i < folders.size(); i++) {
            Path folder = folders.get(i);
            for (Path earlier : folders.subList(0, i)) {
                if (OutputFiles.sameFile(folder, earlier)) {
                    throw new CommandLine.ParameterException(spec.commandLine(), folder + " and " + earlier
                            + " are the same run folder; name each run once");
                }
            }
            RunConfig config = ResumePoint.settings(folder);
            if (config.physics().task() != net.geneticreanimation.sim.Task.DISTANCE) {
                throw new InputFileException(folder.resolve(RunFolder.SETTINGS), 0, "is a run of task "
                        + config.physics().task().key() + ": the original's results are of task distance, so there"
                        + " is nothing to compare it with");
            }
            if (first == null) {
                first = config;
                Optional<String> notComparable = notComparable(config);
                if (notComparable.isPresent()) {
                    throw new InputFileException(folder.resolve(RunFolder.SETTINGS), 0, notComparable.get());
                }
            } else if (!differences(config, first, "", true).isEmpty()) {
                throw new InputFileException(folder.resolve(RunFolder.SETTINGS), 0, "its settings differ from those"
                        + " of " + folders.get(0) + " (" + String.join(", ", differences(config, first, " there", true))
                        + "); compare runs that differ in their seed only");
            }
            Path statsFile = folder.resolve(RunFolder.STATS);
            List<StatsFile.Row> rows = StatsFile.read(statsFile, config);
            if (rows.size() <= last) {
                throw new InputFileException(statsFile, 0, "holds " + rows.size() + " generations; generation "
                        + last + " is not among them");
            }
            for (int g : compared) {
                checkBest(folder, rows.get(g), config);
            }
            ours.add(rows.stream().mapToDouble(StatsFile.Row::max).toArray());
            rolling += ExperimentResults.replayBest(folder.resolve(RunFolder.bestFileName(last)), config).rolls() ? 1 : 0;
        }
        EvolutionComparison comparison = EvolutionComparison.of(compared,
                g -> ours.stream().mapToDouble(b -> b[g]).toArray(), theirs::bestsOf);
        print(spec.commandLine().getOut(), comparison, theirs, rolling, differences(first, RunConfig.defaults(),
                " in the 2009 program", false));
        return ExitCode.OK;
    }

    /** Settings whose runs the 2009 program's worm does not compare with at all: another body, an evolving one. */
    private static Optional<String> notComparable(RunConfig config) {
        if (config.blueprint().evolvesBody() || !config.blueprint().body().equals(BodyDefinition.WORM)) {
            return Optional.of("is a run of " + (config.blueprint().evolvesBody() ? "an evolving body" : "body "
                    + config.blueprint().body().name() + " (" + config.blueprint().body().partCount() + " parts)")
                    + "; the 2009 program evolved the 5-segment worm, so compare-original compares runs of it"
                    + " (body=worm, segments=5, evolve-body=false)");
        }
        return Optional.empty();
    }

    /**
     * The settings (but seed and generations) in which {@code config} differs from {@code other},
     * e.g. "lifespan=200 (4000 there)"; the model too {@code among} runs here (the 2009 program's
     * is neither of this program's models, which both compare with it).
     */
    private static List<String> differences(RunConfig config, RunConfig other, String where, boolean among) {
        List<String> differ = new ArrayList<>();
        for (Setting<?> setting : Setting.values()) {
            if (setting == Setting.SEED || setting == Setting.GENERATIONS || (setting == Setting.MODEL && !among)) {
                continue;
            }
            String ours = setting.textIn(config);
            String theirs = setting.textIn(other);
            if (!ours.equals(theirs)) {
                differ.add(setting.key() + "=" + shown(ours) + " (" + shown(theirs) + where + ")");
            }
        }
        return differ;
    }

    private static String shown(String text) {
        return text.length() > 40 ? text.substring(0, 40) + "..." : text;
    }

    /** Refuses a statistics line whose best is not the fitness recorded in that generation's best file. */
    private static void checkBest(Path folder, StatsFile.Row row, RunConfig config) throws InputFileException {
        Path best = folder.resolve(RunFolder.bestFileName(row.generation()));
        double recorded = PopulationFile.read(best, config).get(0).recordedFitness();
        if (Double.compare(recorded, row.max()) != 0) {
            throw new InputFileException(folder.resolve(RunFolder.STATS), row.generation() + 2, "generation "
                    + row.generation() + "'s best is " + row.max() + ", but " + best.getFileName() + " records "
                    + recorded + "; was the file edited?");
        }
    }

    private void print(PrintWriter out, EvolutionComparison comparison, OriginalEvolution theirs, int rolling,
                       List<String> differences) {
        out.printf(Locale.ROOT, "%d runs here against %d seeds of the 2009 program (%s)%s%n%n", folders.size(),
                theirs.seeds().size(), original, differences.isEmpty() ? "" : "; their settings differ from the 2009"
                        + " program's: " + String.join(", ", differences));
        out.println("| best of generation | here: median (IQR), px | 2009 program: median (IQR), px "
                + "| Mann-Whitney p | A (here better) |");
        out.println("| --- | --- | --- | --- | --- |");
        for (EvolutionComparison.Row row : comparison.rows()) {
            out.printf(Locale.ROOT, "| %d | %s | %s | %.3f | %.2f |%n", row.generation(),
                    EvolutionComparison.medianAndQuartiles(row.ours()),
                    EvolutionComparison.medianAndQuartiles(row.theirs()), row.p(), row.a());
        }
        int last = comparison.rows().get(comparison.rows().size() - 1).generation();
        out.printf(Locale.ROOT, "%nfinal bests (generation %d) rolling here: %d of %d%n", last, rolling, folders.size());
        out.flush();
    }
}
