package net.geneticreanimation.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import net.geneticreanimation.experiment.EvolutionComparison;
import net.geneticreanimation.experiment.ExperimentResults;
import net.geneticreanimation.experiment.OriginalEvolution;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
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
                + "nothing. The figures measured with it are in docs/results.md."})
public final class CompareOriginalCommand implements Callable<Integer> {
    static final Path DEFAULT_ORIGINAL = Path.of("reference", "original-evolution");

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Parameters(paramLabel = "RUN_FOLDER", arity = "1..*", description = "Run folders, one per seed.")
    List<Path> folders;

    @Option(names = "--original", paramLabel = "DIR", description = "The 2009 program's evolution: seed-S/stats.csv "
            + "folders (default: reference/original-evolution).")
    Path original = DEFAULT_ORIGINAL;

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
        for (Path folder : folders) {
            RunConfig config = ResumePoint.settings(folder);
            if (config.physics().task() != net.geneticreanimation.sim.Task.DISTANCE) {
                throw new InputFileException(folder.resolve(RunFolder.SETTINGS), 0, "is a run of task "
                        + config.physics().task().key() + ": the original's results are of task distance, so there"
                        + " is nothing to compare it with");
            }
            Path statsFile = folder.resolve(RunFolder.STATS);
            List<StatsFile.Row> rows = StatsFile.read(statsFile, config);
            if (rows.size() <= last) {
                throw new InputFileException(statsFile, 0, "holds " + rows.size() + " generations; generation "
                        + last + " is not among them");
            }
            ours.add(rows.stream().mapToDouble(StatsFile.Row::max).toArray());
            rolling += ExperimentResults.replayBest(folder.resolve(RunFolder.bestFileName(last)), config).rolls() ? 1 : 0;
        }
        EvolutionComparison comparison = EvolutionComparison.of(compared,
                g -> ours.stream().mapToDouble(b -> b[g]).toArray(), theirs::bestsOf);
        print(spec.commandLine().getOut(), comparison, theirs, rolling);
        return Main.OK;
    }

    private void print(PrintWriter out, EvolutionComparison comparison, OriginalEvolution theirs, int rolling) {
        out.printf(Locale.ROOT, "%d runs here against %d seeds of the 2009 program (%s)%n%n", folders.size(),
                theirs.seeds().size(), original);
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
