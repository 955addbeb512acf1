package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import net.geneticreanimation.evolution.FitnessStats;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.Task;
import net.geneticreanimation.sim.Trial;

/**
 * The one reader and writer of a run's {@code stats.csv}: a header, then one line per finished
 * generation, {@code generation,min,mean,max,failed} (a MAP-Elites run's add {@code coverage,qd_score}:
 * the map's after the generation), in generation order from 0. Numbers are
 * written as Java prints them, which reads back to the same bits, so a file read and written
 * again keeps its bytes (a resumed run's file equals an uninterrupted run's). There are no
 * timings in it, so two runs with the same seed write identical files.
 *
 * <p>The reader accepts exactly what the writer writes: any other spelling of a number (a
 * hand edit) is refused with {@code file:line: problem}, since a run continued from it would
 * no longer be byte-identical to the original. A run of a task other than {@code distance}
 * has one line before the header, {@code # task jump, fitness in px} ({@link TaskLine}); a
 * file without it is of {@code distance}. Stateless and thread-safe.
 */
public final class StatsFile {
    public static final String HEADER = "generation,min,mean,max,failed";
    /** The header of a MAP-Elites run's file, whose lines add the map's coverage and QD-score after the generation. */
    public static final String MAP_HEADER = HEADER + ",coverage,qd_score";
    /** Far above any line this program writes (five numbers of at most 24 characters each). */
    private static final int MAX_LINE_BYTES = 200;

    private StatsFile() {
    }

    /**
     * One generation's line. Immutable.
     *
     * @param min    lowest fitness of the animals whose simulation completed ({@link Score#FAILED_FITNESS} if none did)
     * @param mean   their mean fitness (likewise)
     * @param max    their highest fitness (likewise)
     * @param failed how many animals of the generation failed
     */
    public record Row(int generation, double min, double mean, double max, int failed, double coverage,
                      double qdScore) {
        /** A line of a run other than MAP-Elites: no coverage and QD-score (NaN). */
        public Row(int generation, double min, double mean, double max, int failed) {
            this(generation, min, mean, max, failed, Double.NaN, Double.NaN);
        }

        public Row {
            if (generation < 0 || failed < 0) {
                throw new IllegalArgumentException("generation and failed must not be negative: " + generation
                        + ", " + failed);
            }
            if (!Double.isFinite(min) || !Double.isFinite(mean) || !Double.isFinite(max)) {
                throw new IllegalArgumentException("fitness must be finite: " + min + ", " + mean + ", " + max);
            }
            if (Double.isNaN(coverage) != Double.isNaN(qdScore) || Double.isInfinite(coverage)
                    || Double.isInfinite(qdScore)) {
                throw new IllegalArgumentException("coverage and QD-score are both finite or both absent: "
                        + coverage + ", " + qdScore);
            }
        }

        /** This line with a MAP-Elites map's coverage and QD-score after the generation. */
        public Row withMap(double coverage, double qdScore) {
            return new Row(generation, min, mean, max, failed, coverage, qdScore);
        }

        /** This line without them. */
        public Row withoutMap() {
            return new Row(generation, min, mean, max, failed);
        }

        /** Whether it holds a map's coverage and QD-score. */
        public boolean hasMap() {
            return !Double.isNaN(coverage);
        }

        public static Row of(int generation, FitnessStats stats) {
            return new Row(generation, stats.min(), stats.mean(), stats.max(), stats.failed());
        }

        public static Row of(Generation generation) {
            return of(generation.number(), generation.stats());
        }

        /**
         * Whether any animal of the generation completed its life span, so that min, mean and max are
         * fitnesses. When every animal failed they are {@link Score#FAILED_FITNESS}, which no completed
         * animal can score.
         */
        public boolean anyCompleted() {
            return max != Score.FAILED_FITNESS;
        }

        /** The line as the file holds it, without the line break. */
        public String line() {
            return generation + "," + min + "," + mean + "," + max + "," + failed
                    + (hasMap() ? "," + coverage + "," + qdScore : "");
        }
    }

    /** The whole file's text for {@code rows}, which must be generations 0, 1, 2, ... in order. */
    public static String format(List<Row> rows) {
        return format(rows, Task.DISTANCE);
    }

    /** The whole file's text for {@code rows} of a run of {@code task}. */
    public static String format(List<Row> rows, Task task) {
        StringBuilder text = new StringBuilder();
        if (task != Task.DISTANCE) {
            text.append("# ").append(TaskLine.text(task)).append('\n');
        }
        // A map's figures only when every line has them (lines rebuilt from generation files have none).
        boolean map = !rows.isEmpty() && rows.stream().allMatch(Row::hasMap);
        text.append(map ? MAP_HEADER : HEADER).append('\n');
        for (int g = 0; g < rows.size(); g++) {
            Row row = rows.get(g);
            if (row.generation() != g) {
                throw new IllegalArgumentException("row " + g + " is of generation " + row.generation());
            }
            text.append((map ? row : row.withoutMap()).line()).append('\n');
        }
        return text.toString();
    }

    /** Writes {@code rows} to {@code file} atomically (see {@link AtomicFiles}). */
    public static void write(Path file, List<Row> rows) throws IOException {
        AtomicFiles.write(file, format(rows));
    }

    /** Writes {@code rows} of a run of {@code task} to {@code file} atomically. */
    public static void write(Path file, List<Row> rows, Task task) throws IOException {
        AtomicFiles.write(file, format(rows, task));
    }

    /**
     * Reads the rows of {@code file}; an absent file holds none (no generation finished yet).
     *
     * @param maxGenerations the run's configured generations, from its {@code run.properties}:
     *                       a file holding more is refused
     * @throws InputFileException if the file cannot be read or is not as {@link #write} writes it
     */
    public static List<Row> read(Path file, int maxGenerations) throws InputFileException {
        return read(file, maxGenerations, Double.MAX_VALUE, null);
    }

    /**
     * Reads the rows of {@code file} of the run of {@code config}, as {@link #read(Path, int)}
     * does, and refuses a fitness that no life of the run can score (see
     * {@link Trial#maxFitnessPx}): a value such as 1e308 came from no simulation, and would
     * overflow every figure drawn or computed from it. A file of another task than the run's is
     * refused.
     */
    public static List<Row> read(Path file, RunConfig config) throws InputFileException {
        return read(file, config.generations(), Trial.maxFitnessPx(config.physics(), config.lifespan()),
                config.physics().task());
    }

    /** As {@link #read(Path, RunConfig)}; {@code task} null: of any task. */
    private static List<Row> read(Path file, int maxGenerations, double maxFitness, Task task)
            throws InputFileException {
        if (!Files.exists(file)) {
            return List.of();
        }
        List<String> lines = readLines(file, (long) maxGenerations * MAX_LINE_BYTES + 1000);
        // The task's line, when the file has one, comes before the header.
        int first = !lines.isEmpty() && lines.get(0).startsWith("#") ? 1 : 0;
        Task found = Task.DISTANCE;
        if (first == 1) {
            String comment = lines.get(0).substring(1).strip();
            if (!TaskLine.isTaskLine(comment) || !lines.get(0).equals("# " + comment)) {
                throw new InputFileException(file, 1, "expected the header '" + HEADER + "', or before it '# "
                        + TaskLine.text(Task.JUMP) + "' (the task's line)");
            }
            found = TaskLine.parse(file, 1, comment);
        }
        if (lines.size() <= first || !lines.get(first).equals(HEADER) && !lines.get(first).equals(MAP_HEADER)) {
            throw new InputFileException(file, first + 1, "expected the header '" + HEADER + "'");
        }
        if (task != null) {
            TaskLine.check(file, 1, first == 1, found, task, "the run's settings (" + RunFolder.SETTINGS + ")");
        }
        boolean map = lines.get(first).equals(MAP_HEADER);
        List<String> data = lines.subList(first + 1, lines.size());
        if (data.size() > maxGenerations) {
            throw new InputFileException(file, first + maxGenerations + 2, "holds more generations than the "
                    + maxGenerations + " that " + RunFolder.SETTINGS + " sets");
        }
        List<Row> rows = new ArrayList<>(data.size());
        for (int g = 0; g < data.size(); g++) {
            Row row = parse(file, first + g + 2, g, data.get(g), map);
            for (double fitness : new double[] {row.min(), row.mean(), row.max()}) {
                if (fitness != Score.FAILED_FITNESS && !(Math.abs(fitness) <= maxFitness)) {
                    throw new InputFileException(file, first + g + 2, "records fitness " + fitness + ", which no life of"
                            + " this run can score (at most " + maxFitness + " px either way, or "
                            + Score.FAILED_FITNESS + " when every animal failed)");
                }
            }
            rows.add(row);
        }
        return List.copyOf(rows);
    }

    /**
     * How many generations {@code file} counts (its lines after the header; absent: none), without
     * checking them: to see cheaply whether another process has written it since it was read.
     */
    public static int count(Path file) throws IOException {
        if (!Files.exists(file)) {
            return 0;
        }
        try (Stream<String> lines = Files.lines(file, StandardCharsets.ISO_8859_1)) {
            // Less the header and the task's line before it.
            return (int) Math.max(0, lines.filter(line -> !line.startsWith("#")).count() - 1);
        }
    }

    /** The line of generation {@code generation} in {@code file} as it is now: after its task's line, if it has one. */
    static int lineOf(Path file, int generation) {
        try (Stream<String> lines = Files.lines(file, StandardCharsets.ISO_8859_1)) {
            return generation + 2 + (lines.findFirst().orElse("").startsWith("#") ? 1 : 0);
        } catch (IOException | java.io.UncheckedIOException e) {
            return generation + 2;
        }
    }

    private static Row parse(Path file, int lineNumber, int generation, String line, boolean map)
            throws InputFileException {
        String[] fields = line.split(",", -1);
        int count = map ? 7 : 5;
        if (fields.length != count || !fields[0].equals(Integer.toString(generation))) {
            throw new InputFileException(file, lineNumber, "expected generation " + generation
                    + " as " + count + " comma-separated values, found '" + Numbers.excerpt(line) + "'");
        }
        Double min = Numbers.decimal(fields[1]);
        Double mean = Numbers.decimal(fields[2]);
        Double max = Numbers.decimal(fields[3]);
        Long failed = Numbers.integer(fields[4]);
        if (min == null || mean == null || max == null || failed == null || failed < 0 || failed > Integer.MAX_VALUE) {
            throw new InputFileException(file, lineNumber, "expected finite numbers min,mean,max and a failed count,"
                    + " found '" + Numbers.excerpt(line) + "'");
        }
        Row row = new Row(generation, min, mean, max, (int) (long) failed);
        if (map) {
            Double coverage = Numbers.decimal(fields[5]);
            Double qdScore = Numbers.decimal(fields[6]);
            if (coverage == null || qdScore == null || coverage < 0 || coverage > 1) {
                throw new InputFileException(file, lineNumber, "expected a coverage in [0, 1] and a finite QD-score,"
                        + " found '" + Numbers.excerpt(line) + "'");
            }
            row = row.withMap(coverage, qdScore);
        }
        if (!row.line().equals(line)) {
            throw new InputFileException(file, lineNumber, "is not written as this program writes it ('"
                    + Numbers.excerpt(row.line()) + "'); was it edited?");
        }
        return row;
    }

    private static List<String> readLines(Path file, long maxBytes) throws InputFileException {
        // ISO-8859-1 maps every byte to a character, so junk is reported, not a decoding error.
        return new String(InputFiles.read(file, maxBytes, "statistics file"), StandardCharsets.ISO_8859_1).lines()
                .toList();
    }
}
