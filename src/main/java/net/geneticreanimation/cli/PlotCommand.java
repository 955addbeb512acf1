package net.geneticreanimation.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.ReadFiles;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.render.ChartLook;
import net.geneticreanimation.render.ChartTheme;
import net.geneticreanimation.render.FitnessOverlay;
import net.geneticreanimation.render.FitnessPlot;
import org.jfree.chart.JFreeChart;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code plot}: the fitness chart of one or more run folders as a PNG, with no window. */
@Command(name = "plot",
        description = {"Draw min, mean and max fitness per generation of run folders (from their stats.csv) "
                + "into a PNG, as the window's chart looks: one panel per run, one below the other, or every "
                + "run on one chart with --overlay (max solid, mean dashed, min dotted; failed counts left out).",
                "Needs no display: runs with -Djava.awt.headless=true and no X server. A run still in progress "
                        + "is drawn as far as it got."})
public final class PlotCommand implements Callable<Integer> {
    static final int DEFAULT_WIDTH = 800;
    static final int DEFAULT_PANEL_HEIGHT = 400;
    private static final int MAX_PIXELS = 8000;
    /** A title is a line or two above the chart (longer ones are refused; the chart wraps and cuts the rest). */
    static final int MAX_TITLE = 200;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Parameters(paramLabel = "RUN_FOLDER", arity = "1..*", description = "Run folders to draw.")
    List<Path> folders;

    @Option(names = "--out", paramLabel = "FILE.png", required = true, description = "The picture to write.")
    Path out;

    @Option(names = "--overlay", description = "Draw every run on one chart instead of one panel per run.")
    boolean overlay;

    @Option(names = "--width", paramLabel = "PX", description = "Width of the picture (default: " + DEFAULT_WIDTH + ").")
    Integer width;

    @Option(names = "--height", paramLabel = "PX", description = "Height of the whole picture (default: "
            + DEFAULT_PANEL_HEIGHT + " per panel, at most " + MAX_PIXELS + " in all).")
    Integer height;

    @Option(names = "--title", paramLabel = "TEXT", description = "The chart's title, at most " + MAX_TITLE
            + " characters, wrapped to two lines at most (default: the run folder's name; with several panels, each panel is titled TEXT: its run's name; an overlay has none).")
    String title;

    @Option(names = "--theme", paramLabel = "THEME", description = "dark (as the window shows it, the default) or "
            + "light (white, for print).")
    String theme = ChartTheme.DARK.key();

    @Option(names = "--map", description = "Draw a map-elites run's map instead (one run folder): each cell's elite"
            + " coloured by its fitness over two descriptors, empty cells dark; --width and --height default to "
            + MapPlot.DEFAULT_WIDTH + " x " + MapPlot.DEFAULT_HEIGHT + ".")
    boolean map;

    @Option(names = "--generation", paramLabel = "G", description = "With --map: the map after generation G"
            + " (default: the newest).")
    Integer generation;

    @Option(names = "--x", paramLabel = "DESCRIPTOR", description = "With --map: the descriptor along x (default:"
            + " the run's first).")
    String mapX;

    @Option(names = "--y", paramLabel = "DESCRIPTOR", description = "With --map: the descriptor along y (default:"
            + " the run's second, or its first when --x names the second).")
    String mapY;

    @Override
    public Integer call() throws IOException, InputFileException, InvalidSettingException {
        if (map || generation != null || mapX != null || mapY != null) {
            return new MapPlot(this, spec.commandLine()).draw();
        }
        ChartTheme look = Keyed.byKey(ChartTheme.class, theme).orElseThrow(() -> new CommandLine.ParameterException(
                spec.commandLine(), "--theme must be dark or light, was '" + theme + "'"));
        if (title != null && title.length() > MAX_TITLE) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--title: at most " + MAX_TITLE
                    + " characters, was " + title.length());
        }
        int panels = overlay ? 1 : folders.size();
        if (16 * panels > MAX_PIXELS) {
            throw new CommandLine.ParameterException(spec.commandLine(), folders.size() + " run folders do not fit"
                    + " one picture as panels (at most " + MAX_PIXELS / 16 + "); draw them on one chart with --overlay");
        }
        int w = size("--width", width, DEFAULT_WIDTH, 1);
        // The default shrinks the panels to fit, so that many folders never fail on a height nobody gave.
        int h = size("--height", height, Math.min(DEFAULT_PANEL_HEIGHT * panels, MAX_PIXELS), panels);
        ReadFiles inputs = new ReadFiles();
        folders.forEach(inputs::runFolder);
        OutputFiles.check("--out", out, inputs);
        List<JFreeChart> charts = new ArrayList<>();
        List<FitnessOverlay.Run> runs = new ArrayList<>();
        for (Path folder : folders) {
            RunConfig config = ResumePoint.settings(folder);
            List<StatsFile.Row> rows = StatsFile.read(folder.resolve(RunFolder.STATS), config);
            String name = name(folder);
            if (overlay) {
                runs.add(new FitnessOverlay.Run(name, rows));
            } else {
                String panelTitle = title == null ? name : folders.size() == 1 ? title : title + ": " + name;
                charts.add(ChartLook.restyled(FitnessPlot.of(name, config.ga().populationSize(), rows)
                        .inUnit(config.physics().task().unit()).chart(),
                        panelTitle, look));
            }
        }
        if (overlay) {
            charts.add(ChartLook.restyled(FitnessOverlay.chart(null, runs), title, look));
        }
        OutputFiles.check("--out", out, inputs);
        ChartLook.writePng(out, ChartLook.stack(charts, w, h, look));
        spec.commandLine().getOut().printf(Locale.ROOT, "wrote %s (%d x %d, %d run%s)%n", out, w, h, folders.size(),
                folders.size() == 1 ? "" : "s");
        return ExitCode.OK;
    }

    int size(String option, Integer given, int fallback, int panels) {
        int value = given == null ? fallback : given;
        if (value < 16 * panels || value > MAX_PIXELS) {
            throw new CommandLine.ParameterException(spec.commandLine(), option + " must be in " + 16 * panels
                    + ".." + MAX_PIXELS + " pixels" + (panels > 1 ? " for " + panels + " panels" : "") + ", was " + value);
        }
        return value;
    }

    /** A run's name on its chart: its folder's name (the whole path if it has none, like "."). */
    static String name(Path folder) {
        Path absolute = folder.toAbsolutePath().normalize();
        Path last = absolute.getFileName();
        Path parent = absolute.getParent();
        if (last == null) {
            return absolute.toString();
        }
        // An experiment's runs are all called seed-<s>: name their arm too.
        return parent != null && parent.getFileName() != null && last.toString().startsWith("seed-")
                ? parent.getFileName() + "/" + last : last.toString();
    }
}
