package net.geneticreanimation.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.ReadFiles;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.render.ChartTheme;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.StatsFile;
import net.geneticreanimation.render.MapPainter;
import net.geneticreanimation.render.MapProjection;
import net.geneticreanimation.render.RunMap;
import net.geneticreanimation.search.EliteMap;
import picocli.CommandLine;

/** {@code plot --map}: a map-elites run's map of one generation as a PNG, as the window's map view draws it. */
final class MapPlot {
    static final int DEFAULT_WIDTH = 800;
    static final int DEFAULT_HEIGHT = 600;
    private final PlotCommand options;
    private final CommandLine command;

    MapPlot(PlotCommand options, CommandLine command) {
        this.options = options;
        this.command = command;
    }

    private CommandLine.ParameterException refused(String message) {
        return new CommandLine.ParameterException(command, message);
    }

    /** The position among {@code map}'s descriptors of the one {@code option} names, or {@code fallback} if none is named. */
    private int descriptor(String option, String name, EliteMap map, int fallback) {
        if (name == null) {
            return fallback;
        }
        int d = map.descriptors().indexOf(name);
        if (d < 0) {
            throw refused(option + ": the run's map has no descriptor '" + name + "'; its descriptors are "
                    + String.join(", ", map.descriptors()));
        }
        return d;
    }

    Integer draw() throws IOException, InputFileException, net.geneticreanimation.io.InvalidSettingException {
        if (!options.map) {
            throw refused("--generation, --x and --y go with --map");
        }
        if (options.overlay) {
            throw refused("--map draws one run's map; it has no --overlay");
        }
        if (options.folders.size() != 1) {
            throw refused("--map draws one run folder's map, was given " + options.folders.size());
        }
        if (!options.theme.equals(ChartTheme.DARK.key())) {
            throw refused("--theme: the map is drawn dark, as the window shows it; was '" + options.theme + "'");
        }
        if (options.title != null && options.title.length() > PlotCommand.MAX_TITLE) {
            throw refused("--title: at most " + PlotCommand.MAX_TITLE + " characters, was " + options.title.length());
        }
        int w = options.size("--width", options.width, DEFAULT_WIDTH, 1);
        int h = options.size("--height", options.height, DEFAULT_HEIGHT, 1);
        Path folder = options.folders.get(0);
        ReadFiles inputs = new ReadFiles().runFolder(folder);
        OutputFiles.check("--out", options.out, inputs);
        RunConfig config = ResumePoint.settings(folder);
        if (!RunMap.keepsAMap(config)) {
            throw refused(folder + " is not a map-elites run (its algorithm is " + config.ga().algorithm().key()
                    + "): plot --map draws the map a map-elites run keeps");
        }
        List<StatsFile.Row> rows = StatsFile.read(folder.resolve(RunFolder.STATS), config);
        if (rows.isEmpty()) {
            throw refused(folder + " has no finished generation yet: there is no map to draw");
        }
        int newest = rows.get(rows.size() - 1).generation();
        int g = options.generation == null ? newest : options.generation;
        if (g < 0 || g > newest) {
            throw refused("--generation must be in 0.." + newest + " (the run's generations so far), was " + g);
        }
        Path file = RunMap.file(folder, g);
        inputs.file(file);
        OutputFiles.check("--out", options.out, inputs);
        EliteMap map = RunMap.read(folder, g);
        int namedX = descriptor("--x", options.mapX, map, -1);
        int namedY = descriptor("--y", options.mapY, map, -1);
        // Unnamed: the first two, leaving out the one named.
        int x = namedX >= 0 ? namedX : namedY == 0 ? 1 : 0;
        int y = namedY >= 0 ? namedY : x == 0 ? 1 : 0;
        if (x == y) {
            throw refused("--x and --y name one descriptor, " + map.descriptors().get(x) + "; the map needs two");
        }
        MapProjection projection = RunMap.project(map, x, y, config.physics().task().unit());
        String caption = options.title != null ? options.title : PlotCommand.name(folder) + ", " + RunMap.caption(g, map);
        java.awt.image.BufferedImage image = MapPainter.image(projection.grid(), w, h, caption);
        java.io.ByteArrayOutputStream png = new java.io.ByteArrayOutputStream();
        javax.imageio.ImageIO.write(image, "png", png);
        OutputFiles.write("--out", options.out, inputs, png.toByteArray());
        command.getOut().printf(Locale.ROOT, "wrote %s (%d x %d, generation %d: %d of %d cells filled)%n",
                options.out, w, h, g, map.elites().size(), map.cells());
        return ExitCode.OK;
    }
}
