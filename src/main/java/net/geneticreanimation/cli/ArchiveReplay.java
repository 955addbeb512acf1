package net.geneticreanimation.cli;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.stream.Collectors;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.search.Archives;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.search.NoveltyArchive;
import net.geneticreanimation.sim.Descriptor;
import net.geneticreanimation.sim.Gait;
import net.geneticreanimation.sim.Motion;
import net.geneticreanimation.sim.MotionSummary;
import picocli.CommandLine;

/**
 * {@code replay} of a search's archive ({@code archive-<g>.txt} of a map-elites or novelty run):
 * its lives, each with its recorded fitness and descriptor values (and a map's cell), given the
 * settings any replay of a file in that folder gets. A life's index is its place in the file (a
 * map's: ascending cell order); {@code --all} lists them fittest first, ties in file order.
 * Immutable.
 */
final class ArchiveReplay {
    /** One life of the archive: its cell is empty for a novelty archive. */
    record Life(SavedGenome saved, int[] cell, double[] values) {
        String cellText() {
            return Arrays.stream(cell).mapToObj(Integer::toString).collect(Collectors.joining(","));
        }
    }

    /** A replay's change to what a life is scored under ({@code --terrain}, {@code --task}). */
    interface Rescoring {
        SavedGenome apply(SavedGenome saved) throws InvalidSettingException;
    }

    private final Path file;
    private final EliteMap map;
    private final List<Descriptor> descriptors;
    /** In file order. */
    private final List<Life> lives;

    private ArchiveReplay(Path file, EliteMap map, List<Descriptor> descriptors, List<Life> lives) {
        this.file = file;
        this.map = map;
        this.descriptors = List.copyOf(descriptors);
        this.lives = List.copyOf(lives);
    }

    /** Whether {@code file} is a regular file that begins as a MAP-Elites or novelty archive. */
    static boolean isArchive(Path file) {
        if (!Files.isRegularFile(file)) {
            return false;
        }
        try (BufferedReader reader = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            char[] start = new char[Math.max(EliteMap.HEADER.length(), NoveltyArchive.HEADER.length())];
            int read = reader.read(start);
            String first = read <= 0 ? "" : new String(start, 0, read);
            return first.startsWith(EliteMap.HEADER) || first.startsWith(NoveltyArchive.HEADER);
        } catch (IOException e) {
            return false;
        }
    }

    /**
     * Reads the archive {@code file}, its lives given the settings of the run.properties beside it
     * (overridden by {@code configOverride}).
     *
     * @throws InputFileException naming the file and line of the first problem
     */
    static ArchiveReplay read(Path file, Optional<Path> configOverride)
            throws InputFileException, InvalidSettingException {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (CharacterCodingException e) {
            throw new InputFileException(file, 0, "is not UTF-8 text");
        } catch (IOException e) {
            throw new InputFileException(file, 0, "cannot be read: " + e.getMessage());
        }
        EliteMap map = null;
        List<String> keys;
        List<Genome> genomes = new ArrayList<>();
        List<Double> fitness = new ArrayList<>();
        List<int[]> cells = new ArrayList<>();
        List<double[]> values = new ArrayList<>();
        NoveltyArchive archive = null;
        try {
            if (text.startsWith(EliteMap.HEADER)) {
                map = EliteMap.parse(file, text);
            } else {
                archive = NoveltyArchive.parse(file, text);
            }
        } catch (Archives.Unreadable e) {
            throw new InputFileException(file, e.line(), e.problem());
        }
        if (map != null) {
            keys = map.descriptors();
            for (EliteMap.Elite elite : map.elites()) {
                genomes.add(elite.genome());
                fitness.add(elite.fitness());
                cells.add(elite.cell());
                values.add(elite.values());
            }
        } else {
            keys = archive.descriptors();
            for (NoveltyArchive.Member member : archive.members()) {
                genomes.add(member.genome());
                fitness.add(member.fitness());
                cells.add(new int[0]);
                values.add(member.values());
            }
        }
        List<SavedGenome> saved = SavedGenome.of(file, genomes, fitness, lineOf(text, "genes="), configOverride);
        SavedGenome any = saved.isEmpty() ? null : saved.get(0);
        List<Descriptor> descriptors = new ArrayList<>();
        for (String key : keys) {
            Descriptor descriptor = Descriptor.ofKey(key).orElseThrow(() -> new InputFileException(file,
                    lineOf(text, "descriptors="), "no descriptor '" + key + "'; the descriptors are "
                    + Keyed.keys(Descriptor.ALL)));
            if (any != null && descriptor.problemFor(any.config().blueprint().body()) != null) {
                throw new InputFileException(file, lineOf(text, "descriptors="),
                        descriptor.problemFor(any.config().blueprint().body()) + " (the settings read with it: "
                                + any.settingsSource() + ")");
            }
            descriptors.add(descriptor);
        }
        List<Life> lives = new ArrayList<>();
        for (int i = 0; i < saved.size(); i++) {
            lives.add(new Life(saved.get(i), cells.get(i), values.get(i)));
        }
        return new ArchiveReplay(file, map, descriptors, lives);
    }

    /** The 1-based line of {@code text} that starts with {@code prefix}, or 0. */
    private static int lineOf(String text, String prefix) {
        String[] lines = text.replace("\r\n", "\n").split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            if (lines[i].startsWith(prefix)) {
                return i + 1;
            }
        }
        return 0;
    }

    private String kind() {
        return map != null ? "elites" : "members";
    }

    /** Its lives fittest first by recorded fitness, ties in file order. */
    List<Life> fittestFirst() {
        List<Life> sorted = new ArrayList<>(lives);
        sorted.sort(Comparator.comparingDouble((Life l) -> l.saved().recordedFitness()).reversed()
                .thenComparingInt(l -> l.saved().index()));
        return sorted;
    }

    /**
     * The life to replay: at {@code index} in the file, else in {@code cell} (a map's, as
     * "i,j"), else the fittest (the first of equals).
     */
    SavedGenome pick(CommandLine commandLine, Integer index, String cell) throws InputFileException {
        if (lives.isEmpty()) {
            throw new InputFileException(file, 0, "holds no " + kind() + " to replay");
        }
        if (index != null) {
            if (index >= lives.size()) {
                throw new InputFileException(file, 0, "has " + lives.size() + " " + kind() + "; index " + index
                        + " is outside 0.." + (lives.size() - 1));
            }
            return lives.get(index).saved();
        }
        if (cell != null) {
            if (map == null) {
                throw new CommandLine.ParameterException(commandLine, "--cell picks an elite of a MAP-Elites archive; "
                        + file + " is a novelty archive (give --index)");
            }
            int[] wanted = parseCell(commandLine, cell);
            return lives.stream().filter(l -> Arrays.equals(l.cell(), wanted)).findFirst()
                    .orElseThrow(() -> new CommandLine.ParameterException(commandLine, "--cell " + cell
                            + ": that cell of " + file + " holds no elite ('replay " + file
                            + " --headless --all' lists its " + lives.size() + ")")).saved();
        }
        return fittestFirst().get(0).saved();
    }

    private int[] parseCell(CommandLine commandLine, String cell) {
        int[] resolution = map.resolution();
        String shape = Arrays.stream(resolution).mapToObj(r -> "0.." + (r - 1)).collect(Collectors.joining(", "));
        String[] parts = cell.split(",", -1);
        String problem = "--cell must be one index per descriptor of the map (" + String.join(",", map.descriptors())
                + "), each in " + shape + ", was '" + cell + "'";
        if (parts.length != resolution.length) {
            throw new CommandLine.ParameterException(commandLine, problem);
        }
        int[] wanted = new int[parts.length];
        for (int d = 0; d < parts.length; d++) {
            try {
                wanted[d] = Integer.parseInt(parts[d].strip());
            } catch (NumberFormatException e) {
                throw new CommandLine.ParameterException(commandLine, problem);
            }
            if (wanted[d] < 0 || wanted[d] >= resolution[d]) {
                throw new CommandLine.ParameterException(commandLine, problem);
            }
        }
        return wanted;
    }

    /** The CSV header of {@code --all} of an archive. */
    String header(boolean legged) {
        StringBuilder header = new StringBuilder(ReplayCommand.ALL_HEADER.replace("\n", ""));
        if (legged) {
            header.append(ReplayCommand.LEGGED_COLUMNS);
        }
        for (Descriptor d : descriptors) {
            header.append(",descriptor_").append(d.key());
        }
        for (Descriptor d : descriptors) {
            header.append(",recorded_descriptor_").append(d.key());
        }
        for (int d = 0; map != null && d < descriptors.size(); d++) {
            header.append(",cell_").append(descriptors.get(d).key());
        }
        return header.append('\n').toString();
    }

    /**
     * {@code replay --headless --all} of the archive: a CSV line per life, fittest first, then a
     * summary; with {@code check}, exit 1 unless every fitness and descriptor value recomputed
     * equals the recorded one, naming the first that does not.
     *
     * @param csv where the lines go, or null for standard output (the summary then on standard error)
     */
    int replayAll(CommandLine commandLine, Rescoring rescoring, boolean check, StringBuilder csv) throws Exception {
        PrintWriter out = commandLine.getOut();
        PrintWriter summaryOut = csv == null ? commandLine.getErr() : out;
        List<Life> listed = fittestFirst();
        List<SavedGenome> rescored = new ArrayList<>();
        for (Life life : listed) {
            rescored.add(rescoring.apply(life.saved()));
        }
        boolean legged = !rescored.isEmpty() && Gait.legged(rescored.get(0).config().blueprint().body());
        String header = header(legged);
        if (csv == null) {
            out.print(header);
        } else {
            csv.append(header);
        }
        String cells = map == null ? "" : String.format(Locale.ROOT, " of a map of %d cells", map.cells());
        summaryOut.printf(Locale.ROOT, "%s: %d %s%s, fittest first (settings: %s, %d steps)%n", file, lives.size(),
                kind(), cells, rescored.isEmpty() ? "-" : rescored.get(0).settingsSource(),
                rescored.isEmpty() ? 0 : rescored.get(0).config().lifespan());
        summaryOut.flush();
        List<Motion> motions = new ArrayList<>();
        List<Double> recorded = new ArrayList<>();
        int mismatches = 0;
        String first = null;
        for (int k = 0; k < listed.size(); k++) {
            Life life = listed.get(k);
            SavedGenome saved = rescored.get(k);
            double[] values = new double[descriptors.size()];
            Motion m = Motion.of(saved.genome(), saved.config().physics(), saved.config().blueprint(),
                    saved.config().lifespan(), descriptors, values);
            motions.add(m);
            recorded.add(saved.recordedFitness());
            String differs = Double.compare(m.fitness(), saved.recordedFitness()) != 0
                    ? "fitness " + m.fitness() + ", recorded " + saved.recordedFitness() : null;
            for (int d = 0; differs == null && d < values.length; d++) {
                if (Double.compare(values[d], life.values()[d]) != 0) {
                    differs = "descriptor " + descriptors.get(d).key() + " " + values[d] + ", recorded "
                            + life.values()[d];
                }
            }
            if (differs != null) {
                mismatches++;
                if (first == null) {
                    first = "#" + saved.index() + (map == null ? "" : " (cell " + life.cellText() + ")") + ": " + differs;
                }
            }
            StringBuilder line = new StringBuilder(ReplayCommand.csvField(saved.file().toString())).append(',')
                    .append(saved.index()).append(',').append(saved.recordedFitness()).append(',').append(m.fitness())
                    .append(',').append(m.failed()).append(',').append(m.gait()).append(',').append(m.turns())
                    .append(',').append(m.airborneShare()).append(',').append(m.highestJumpPx()).append(',')
                    .append(m.settledAirborneShare()).append(',').append(m.settledHighestJumpPx()).append(',')
                    .append(m.settledLargestBend()).append(',').append(m.settledFoldedShare()).append(',')
                    .append(m.workPx()).append(legged ? ReplayCommand.legColumns(m) : "");
            for (double v : values) {
                line.append(',').append(v);
            }
            for (double v : life.values()) {
                line.append(',').append(v);
            }
            for (int c : life.cell()) {
                line.append(',').append(c);
            }
            line.append('\n');
            if (csv == null) {
                out.print(line);
            } else {
                csv.append(line);
            }
        }
        out.flush();
        if (!motions.isEmpty()) {
            ReplayCommand.printSummary(summaryOut, MotionSummary.of(motions), recorded,
                    BodyDefinition.plural(List.of(rescored.get(0).config().blueprint().body())));
        }
        if (check) {
            summaryOut.println(mismatches == 0 ? "  every recomputed fitness and descriptor value matches the recorded"
                    + " one exactly" : "  MISMATCH: " + mismatches + " of " + motions.size() + " " + kind()
                    + " differ from the archive; the first, " + first);
        }
        summaryOut.flush();
        return check && mismatches > 0 ? ExitCode.FAILURE : ExitCode.OK;
    }
}
