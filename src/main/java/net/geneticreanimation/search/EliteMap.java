package net.geneticreanimation.search;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.TreeMap;
import net.geneticreanimation.evolution.Genome;

/**
 * A MAP-Elites archive: a grid over two or more behaviour descriptors, each cut into {@code
 * resolution} equal cells between its low and high (values beyond are counted in the edge cell),
 * and at most one elite per cell, the fittest life seen there. Immutable: arrays are copied in and
 * out; {@link #with} gives a new map.
 *
 * <p>Its file ({@code archive-<g>.txt} of a run folder: the map after generation g) is text:
 * <pre>
 * # MAP-Elites archive: an elite per cell of a grid over behaviour descriptors
 * format=map-elites-1
 * descriptors=airborne,turns
 * resolution=10,10
 * low=0.0,-20.0
 * high=1.0,20.0
 * qd-shift=1533333.3333333333
 * genes=25
 * elites=2
 * 0 3 41.25 0.0125 -13.75 0.1 -0.98 ... (25 genes)
 * 4 9 -3.5 0.43 19.2 ...
 * </pre>
 * one line per elite in ascending cell order (the first descriptor's cell varies slowest): its
 * cell (0-based, one per descriptor), fitness, descriptor values and genes, every number as
 * Java prints it, so reading gives back the same bits. A cell must be the one its values fall in.
 * {@code qd-shift} is what is added to each elite's fitness for the {@linkplain #qdScore QD-score}.
 *
 * @see #read(Path)
 */
public final class EliteMap {
    /** The value of the {@code format} line. */
    public static final String FORMAT = "map-elites-1";
    /** The first line of a file. */
    public static final String HEADER = "# MAP-Elites archive: an elite per cell of a grid over behaviour descriptors";
    /** The most cells a map may have. */
    public static final int MAX_CELLS = 1_000_000;

    /** One cell's elite. Immutable. */
    public static final class Elite {
        private final int[] cell;
        private final double fitness;
        private final double[] values;
        private final Genome genome;

        public Elite(int[] cell, double fitness, double[] values, Genome genome) {
            if (!Double.isFinite(fitness)) {
                throw new IllegalArgumentException("an elite's fitness must be finite, was " + fitness);
            }
            this.cell = cell.clone();
            this.fitness = fitness;
            this.values = values.clone();
            this.genome = genome;
        }

        /** Its cell, one index per descriptor. */
        public int[] cell() {
            return cell.clone();
        }

        public double fitness() {
            return fitness;
        }

        /** Its descriptor values, in the map's descriptor order. */
        public double[] values() {
            return values.clone();
        }

        public Genome genome() {
            return genome;
        }
    }

    private final List<String> descriptors;
    private final int[] resolution;
    private final double[] low;
    private final double[] high;
    private final double qdShift;
    /** By {@link #index} of the cell. */
    private final TreeMap<Integer, Elite> elites;

    /**
     * An empty map.
     *
     * @throws IllegalArgumentException unless there are two or more descriptors, each with a
     *                                  resolution of at least 1 and a finite low below its high,
     *                                  at most {@link #MAX_CELLS} cells, and a finite shift
     */
    public EliteMap(List<String> descriptors, int[] resolution, double[] low, double[] high, double qdShift) {
        this(descriptors, resolution, low, high, qdShift, new TreeMap<>());
    }

    private EliteMap(List<String> descriptors, int[] resolution, double[] low, double[] high, double qdShift,
                     TreeMap<Integer, Elite> elites) {
        String problem = gridProblem(descriptors.size(), resolution, low, high);
        if (problem != null) {
            throw new IllegalArgumentException(problem);
        }
        if (!Double.isFinite(qdShift)) {
            throw new IllegalArgumentException("the QD-score shift must be finite, was " + qdShift);
        }
        this.descriptors = List.copyOf(descriptors);
        this.resolution = resolution.clone();
        this.low = low.clone();
        this.high = high.clone();
        this.qdShift = qdShift;
        this.elites = elites;
    }

    /** Why these are not a grid, or null if they are: the one place that rule lives. */
    public static String gridProblem(int descriptors, int[] resolution, double[] low, double[] high) {
        if (descriptors < 2) {
            return "a map needs two or more descriptors, has " + descriptors;
        }
        if (resolution.length != descriptors || low.length != descriptors || high.length != descriptors) {
            return "a map needs a resolution, a low and a high for each of its " + descriptors + " descriptors";
        }
        long cells = 1;
        for (int d = 0; d < descriptors; d++) {
            if (resolution[d] < 1) {
                return "a grid of 0 cells: the resolution must be at least 1, was " + resolution[d];
            }
            if (!Double.isFinite(low[d]) || !Double.isFinite(high[d]) || !(low[d] < high[d])) {
                return "descriptor " + (d + 1) + "'s range must be finite with its low below its high, was ["
                        + low[d] + ", " + high[d] + "]";
            }
            cells *= resolution[d];
            if (cells > MAX_CELLS) {
                return "a map may have at most " + MAX_CELLS + " cells";
            }
        }
        return null;
    }

    public List<String> descriptors() {
        return descriptors;
    }

    /** Cells per descriptor. */
    public int[] resolution() {
        return resolution.clone();
    }

    public double[] low() {
        return low.clone();
    }

    public double[] high() {
        return high.clone();
    }

    /** What the {@link #qdScore} adds to each elite's fitness, so that every term is positive. */
    public double qdShift() {
        return qdShift;
    }

    /** How many cells the grid has. */
    public int cells() {
        int cells = 1;
        for (int n : resolution) {
            cells *= n;
        }
        return cells;
    }

    /** The elites in ascending cell order. */
    public List<Elite> elites() {
        return Collections.unmodifiableList(new ArrayList<>(elites.values()));
    }

    /** The share of the cells that hold an elite, in [0, 1]. */
    public double coverage() {
        return (double) elites.size() / cells();
    }

    /** The sum over the elites of their fitness plus {@link #qdShift}, in ascending cell order. */
    public double qdScore() {
        double sum = 0;
        for (Elite elite : elites.values()) {
            sum += elite.fitness + qdShift;
        }
        return sum;
    }

    /** The elite of {@code cell}, if it has one. */
    public Optional<Elite> at(int... cell) {
        return Optional.ofNullable(elites.get(index(cell)));
    }

    /** The cell {@code values} fall in: each value's, those beyond the range in the edge cell (NaN in the first). */
    public int[] cellOf(double[] values) {
        if (values.length != descriptors.size()) {
            throw new IllegalArgumentException("a map of " + descriptors.size() + " descriptors, given "
                    + values.length + " values");
        }
        int[] cell = new int[values.length];
        for (int d = 0; d < values.length; d++) {
            double position = (values[d] - low[d]) / (high[d] - low[d]) * resolution[d];
            cell[d] = position >= resolution[d] ? resolution[d] - 1 : position > 0 ? (int) position : 0;
        }
        return cell;
    }

    /** The cell's place in ascending order: the first descriptor's index varies slowest. */
    int index(int[] cell) {
        if (cell.length != resolution.length) {
            throw new IllegalArgumentException("a cell of a map of " + resolution.length + " descriptors has "
                    + resolution.length + " indices, not " + cell.length);
        }
        int index = 0;
        for (int d = 0; d < cell.length; d++) {
            if (cell[d] < 0 || cell[d] >= resolution[d]) {
                throw new IllegalArgumentException("cell index " + cell[d] + " is outside [0, " + resolution[d] + ")");
            }
            index = index * resolution[d] + cell[d];
        }
        return index;
    }

    /**
     * This map with a life of {@code fitness} and {@code values} offered to its cell: it becomes
     * the cell's elite if the cell is empty or its elite is less fit (a tie keeps the elite).
     */
    public EliteMap with(double fitness, double[] values, Genome genome) {
        int[] cell = cellOf(values);
        int index = index(cell);
        Elite held = elites.get(index);
        if (held != null && !(fitness > held.fitness)) {
            return this;
        }
        TreeMap<Integer, Elite> next = new TreeMap<>(elites);
        next.put(index, new Elite(cell, fitness, values, genome));
        return new EliteMap(descriptors, resolution, low, high, qdShift, next);
    }

    /** The file's text ({@link EliteMap}). */
    public String text() {
        StringBuilder text = new StringBuilder(HEADER).append('\n');
        text.append("format=").append(FORMAT).append('\n');
        text.append("descriptors=").append(String.join(",", descriptors)).append('\n');
        text.append("resolution=").append(join(Arrays.stream(resolution).mapToObj(Integer::toString).toList()))
                .append('\n');
        text.append("low=").append(join(Arrays.stream(low).mapToObj(Double::toString).toList())).append('\n');
        text.append("high=").append(join(Arrays.stream(high).mapToObj(Double::toString).toList())).append('\n');
        text.append("qd-shift=").append(qdShift).append('\n');
        text.append("genes=").append(elites.isEmpty() ? 0 : elites.firstEntry().getValue().genome.length())
                .append('\n');
        text.append("elites=").append(elites.size()).append('\n');
        for (Elite elite : elites.values()) {
            StringBuilder line = new StringBuilder();
            for (int c : elite.cell) {
                line.append(c).append(' ');
            }
            line.append(elite.fitness);
            for (double v : elite.values) {
                line.append(' ').append(v);
            }
            for (double gene : elite.genome.genes()) {
                line.append(' ').append(gene);
            }
            text.append(line).append('\n');
        }
        return text.toString();
    }

    private static String join(List<String> parts) {
        return String.join(",", parts);
    }

    /**
     * Reads a map from {@code file}, refusing anything not in the format: every key in order,
     * every number finite, every cell inside the grid, in ascending order and the one its values
     * fall in, every gene in [-1, 1].
     *
     * @throws Archives.Unreadable naming the file and line of the first problem
     */
    public static EliteMap read(Path file) throws IOException {
        return parse(file, Files.readString(file, StandardCharsets.UTF_8));
    }

    /** As {@link #read}, from {@code text} said to be {@code file}'s. */
    public static EliteMap parse(Path file, String text) {
        return new Reader(file, text).map();
    }

    private static final class Reader {
        private final Path file;
        private final String[] lines;
        private int at;

        Reader(Path file, String text) {
            this.file = file;
            this.lines = text.replace("\r\n", "\n").split("\n", -1);
        }

        EliteMap map() {
            if (!next().equals(HEADER)) {
                throw bad("is not a MAP-Elites archive: its first line must be \"" + HEADER + "\"");
            }
            String format = value("format");
            if (!format.equals(FORMAT)) {
                throw bad("format " + format + " is not " + FORMAT);
            }
            List<String> descriptors = List.of(value("descriptors").split(",", -1));
            if (descriptors.stream().anyMatch(String::isBlank)) {
                throw bad("a descriptor name is empty");
            }
            int d = descriptors.size();
            int[] resolution = Arrays.stream(numbers("resolution", d)).mapToInt(v -> (int) v).toArray();
            for (int r = 0; r < d; r++) {
                if (resolution[r] != numbers[r]) {
                    throw bad("a resolution must be a whole number, was " + numbers[r]);
                }
                if (resolution[r] < 1) {
                    throw bad("a grid of 0 cells: the resolution must be at least 1, was " + resolution[r]);
                }
            }
            double[] low = numbers("low", d);
            double[] high = numbers("high", d);
            String grid = gridProblem(d, resolution, low, high);
            if (grid != null) {
                throw bad(grid);
            }
            double qdShift = numbers("qd-shift", 1)[0];
            int genes = count("genes");
            int count = count("elites");
            EliteMap map = new EliteMap(descriptors, resolution, low, high, qdShift);
            int previous = -1;
            for (int e = 0; e < count; e++) {
                if (at >= lines.length || lines[at].isEmpty()) {
                    at++;
                    throw bad("missing: the file says " + count + " elites and holds " + e);
                }
                String[] tokens = next().trim().split("\\s+");
                if (tokens.length != 2 * d + 1 + genes) {
                    throw bad("an elite has " + d + " cell indices, a fitness, " + d + " descriptor values and "
                            + genes + " genes: " + (2 * d + 1 + genes) + " numbers, not " + tokens.length);
                }
                int[] cell = new int[d];
                for (int i = 0; i < d; i++) {
                    cell[i] = parseIndex(tokens[i], resolution[i]);
                }
                double fitness = parseFinite(tokens[d]);
                double[] values = new double[d];
                for (int i = 0; i < d; i++) {
                    values[i] = parseFinite(tokens[d + 1 + i]);
                }
                double[] genome = new double[genes];
                for (int g = 0; g < genes; g++) {
                    genome[g] = parseFinite(tokens[2 * d + 1 + g]);
                    String problem = Genome.geneProblem(genome[g]);
                    if (problem != null) {
                        throw bad("gene " + (g + 1) + " " + problem);
                    }
                }
                if (!Arrays.equals(cell, map.cellOf(values))) {
                    throw bad("cell " + Arrays.toString(cell) + " is not the one its descriptor values "
                            + Arrays.toString(values) + " fall in, " + Arrays.toString(map.cellOf(values)));
                }
                int index = map.index(cell);
                if (index <= previous) {
                    throw bad("the elites must be in ascending cell order, one per cell");
                }
                previous = index;
                TreeMap<Integer, Elite> next = new TreeMap<>(map.elites);
                next.put(index, new Elite(cell, fitness, values, new Genome(genome)));
                map = new EliteMap(descriptors, resolution, low, high, qdShift, next);
            }
            while (at < lines.length) {
                if (!next().isBlank()) {
                    throw bad("more lines than the " + count + " elites the file says it holds");
                }
            }
            return map;
        }

        private double[] numbers;

        private String next() {
            return lines[at++];
        }

        private Archives.Unreadable bad(String problem) {
            return new Archives.Unreadable(file, at, problem);
        }

        private String value(String key) {
            if (at >= lines.length) {
                at++;
                throw bad("missing: expected " + key + "=...");
            }
            String line = next();
            if (!line.startsWith(key + "=")) {
                throw bad("expected " + key + "=..., found \"" + shortened(line) + "\"");
            }
            return line.substring(key.length() + 1).trim();
        }

        private double[] numbers(String key, int expected) {
            String[] parts = value(key).split(",", -1);
            if (parts.length != expected) {
                throw bad(key + " needs " + expected + " values, one per descriptor; has " + parts.length);
            }
            numbers = new double[parts.length];
            for (int i = 0; i < parts.length; i++) {
                numbers[i] = parseFinite(parts[i].trim());
            }
            return numbers;
        }

        private int count(String key) {
            String text = value(key);
            try {
                int count = Integer.parseInt(text);
                if (count < 0) {
                    throw bad(key + " must be at least 0, was " + count);
                }
                return count;
            } catch (NumberFormatException e) {
                throw bad(key + " must be a whole number, was \"" + shortened(text) + "\"");
            }
        }

        private int parseIndex(String token, int resolution) {
            try {
                int index = Integer.parseInt(token);
                if (index < 0 || index >= resolution) {
                    throw bad("cell index " + index + " is outside [0, " + resolution + ")");
                }
                return index;
            } catch (NumberFormatException e) {
                throw bad("a cell index must be a whole number, was \"" + shortened(token) + "\"");
            }
        }

        private double parseFinite(String token) {
            try {
                double value = Double.parseDouble(token);
                if (!Double.isFinite(value)) {
                    throw bad("a number must be finite, was " + token);
                }
                return value;
            } catch (NumberFormatException e) {
                throw bad("not a number: \"" + shortened(token) + "\"");
            }
        }

        private static String shortened(String text) {
            return text.length() <= 40 ? text : text.substring(0, 40) + "...";
        }
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "EliteMap(%s, %d of %d cells)", descriptors, elites.size(), cells());
    }
}
