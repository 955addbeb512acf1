package net.geneticreanimation.io;

import java.io.BufferedReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import net.geneticreanimation.brain.Brain;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.sim.Task;

/**
 * The original's population file, the one format for populations and single genomes:
 * <pre>
 * #   populationeSize
 * #   genotypeSize
 * # * fitness genotype
 * 10
 * 25
 * 412.3779 0.1234 -0.98 ... (25 weights)
 * </pre>
 * Three comment lines, the population size, the genotype size, then one line per individual:
 * its fitness and its weights as Java prints doubles, each followed by a space. The header's
 * spelling is the original's, so the original program can read what we write. A genome file
 * is a population file of one individual. A run of a task other than {@code distance} adds the
 * comment line {@code #   task jump, fitness in px} ({@link TaskLine}) after the header's (and
 * after the body genes' line): a file without it is of {@code distance}.
 *
 * <p>Reading is strict, since users share and hand-edit these files: every problem is reported
 * as {@code file:line: problem}. Windows line endings, trailing white space and the byte order
 * mark some Windows editors put first are accepted;
 * a recorded fitness may be {@code NaN} (the original wrote that for a vanished worm).
 * Stateless and thread-safe.
 */
public final class PopulationFile {
    public static final String HEADER = "#   populationeSize\n#   genotypeSize\n# * fitness genotype\n";
    /**
     * The fourth comment line of a file whose genomes carry body genes after the weights
     * (evolve-body runs), followed by their count: the format's second version. The original's
     * files, and ours of fixed bodies, have no such line.
     */
    public static final String BODY_GENES = "bodyGenes";
    /** Guards against absurd sizes before any memory is spent on them. */
    public static final int MAX_POPULATION = net.geneticreanimation.evolution.GaSettings.MAX_POPULATION;
    public static final int MAX_GENOTYPE = 10_000;
    public static final long MAX_FILE_BYTES = 256L * 1024 * 1024;
    /** Room for an individual of the largest genotype, each number printed in full. */
    static final int MAX_LINE_CHARS = 32 * (MAX_GENOTYPE + 1);
    /** The line of the population size, and of the first individual (1-based). */
    public static final int SIZE_LINE = 4;
    public static final int FIRST_INDIVIDUAL_LINE = 6;

    private static final Pattern WHITE_SPACE = Pattern.compile("\\s+");

    private PopulationFile() {
    }

    /** One individual as read: its recorded fitness (NaN when the file says so) and its genome. */
    public record Entry(double recordedFitness, Genome genome) {
    }

    /** The file's text for {@code individuals} of fixed bodies (no body genes), in order. */
    public static String format(List<Individual> individuals) {
        return format(individuals, 0);
    }

    /** The file's text for {@code individuals}, whose genomes end in {@code bodyGenes} body genes, in order. */
    public static String format(List<Individual> individuals, int bodyGenes) {
        return format(individuals, bodyGenes, Task.DISTANCE);
    }

    /** The file's text for {@code individuals}, with {@code bodyGenes} body genes, whose fitness is of {@code task}. */
    public static String format(List<Individual> individuals, int bodyGenes, Task task) {
        if (individuals.isEmpty()) {
            throw new IllegalArgumentException("nothing to write");
        }
        int length = individuals.get(0).genome().length();
        StringBuilder text = new StringBuilder(HEADER);
        if (bodyGenes > 0) {
            text.append("#   ").append(BODY_GENES).append(' ').append(bodyGenes).append('\n');
        }
        if (task != Task.DISTANCE) {
            text.append("#   ").append(TaskLine.text(task)).append('\n');
        }
        text.append(individuals.size()).append('\n').append(length).append('\n');
        for (Individual individual : individuals) {
            if (individual.genome().length() != length) {
                throw new IllegalArgumentException("genomes differ in length");
            }
            text.append(individual.fitness()).append(' ');
            for (int i = 0; i < length; i++) {
                text.append(individual.genome().gene(i)).append(' ');
            }
            text.append('\n');
        }
        return text.toString();
    }

    /** Writes {@code individuals} atomically to {@code file}. */
    public static void write(Path file, List<Individual> individuals) throws IOException {
        AtomicFiles.write(file, format(individuals));
    }

    /** Writes {@code individuals}, whose genomes end in {@code bodyGenes} body genes, atomically to {@code file}. */
    public static void write(Path file, List<Individual> individuals, int bodyGenes) throws IOException {
        AtomicFiles.write(file, format(individuals, bodyGenes));
    }

    /** Writes {@code individuals}, with {@code bodyGenes} body genes and fitness of {@code task}, atomically to {@code file}. */
    public static void write(Path file, List<Individual> individuals, int bodyGenes, Task task) throws IOException {
        AtomicFiles.write(file, format(individuals, bodyGenes, task));
    }

    /**
     * Reads a population file whose genomes must have {@code genomeLength} genes.
     *
     * @throws InputFileException naming the file and line of the first problem
     */
    public static List<Entry> read(Path file, int genomeLength) throws InputFileException {
        return readKeepingBytes(file, genomeLength, -1, "").entries();
    }

    /**
     * Reads a population file whose genomes must have the genome length of {@code config}'s
     * body and brain; a file of another length is refused naming both and the settings, and so
     * is a file whose fitness is of another task than {@code config}'s.
     */
    public static List<Entry> read(Path file, RunConfig config) throws InputFileException {
        Contents contents = readKeepingBytes(file, config);
        TaskLine.check(file, contents.taskLine(), contents.taskStated(), contents.task(), config.physics().task(),
                "the settings read with it");
        return contents.entries();
    }

    /**
     * A population file as read: its individuals, and its bytes exactly as they were (to keep a
     * copy). The bytes are shared, not copied, since they may be hundreds of megabytes: read them only.
     *
     * @param task     the task its fitness is of ({@code distance} when it says none)
     * @param taskLine the line that says so, or where it would be
     * @param taskStated whether the file has a task line (files of runs made before task lines have none)
     */
    public record Contents(List<Entry> entries, byte[] bytes, Task task, int taskLine, boolean taskStated) {
        public Contents {
            entries = List.copyOf(entries);
        }
    }

    /**
     * Reads a population file once (it may be a pipe, which cannot be read twice) and keeps its
     * bytes, so that a copy of it is the file itself, byte order mark and any encoding included.
     * Its task is not checked: a start population's fitness is not used.
     *
     * @throws InputFileException naming the file and line of the first problem
     */
    public static Contents readKeepingBytes(Path file, RunConfig config) throws InputFileException {
        return readKeepingBytes(file, config.genomeLength(), config.blueprint().bodyGenes(), config.brainSettings());
    }

    /**
     * As {@link #readKeepingBytes(Path, RunConfig)}, for {@code genomeLength} genes, {@code bodyGenes}
     * of them body genes (−1: as the file says), that {@code settings} (or "") imply.
     */
    private static Contents readKeepingBytes(Path file, int genomeLength, int bodyGenes, String settings)
            throws InputFileException {
        byte[] bytes = InputFiles.read(file, MAX_FILE_BYTES, "population file");
        // ISO-8859-1 maps every byte to a character, so binary junk reaches the parser and is
        // reported with its line instead of failing as a decoding error. The reader decodes as
        // it goes: the text is never held beside the bytes.
        try (BufferedReader reader = new BufferedReader(new InputStreamReader(new ByteArrayInputStream(bytes),
                StandardCharsets.ISO_8859_1))) {
            Parser parser = new Parser(file, reader, genomeLength, bodyGenes, settings);
            List<Entry> entries = parser.parse();
            return new Contents(entries, bytes, parser.task, parser.taskLine, parser.taskStated);
        } catch (IOException e) {
            throw new InputFileException(file, 0, "cannot read: " + e.getMessage(), e);
        }
    }

    private static final class Parser {
        private final Path file;
        private final BufferedReader reader;
        private final int genomeLength;
        private final int bodyGenes;
        private final String settings;
        private int lineNumber;
        /** The line of the body genes' count, or 0 if the file has none. */
        private int bodyGenesLine;
        /** The task the file's fitness is of, and its line (where it would be if the file has none). */
        private Task task = Task.DISTANCE;
        private int taskLine;
        private boolean taskStated;

        Parser(Path file, BufferedReader reader, int genomeLength, int bodyGenes, String settings) {
            this.file = file;
            this.reader = reader;
            this.genomeLength = genomeLength;
            this.bodyGenes = bodyGenes;
            this.settings = settings;
        }

        /**
         * The count of a fourth comment line "#   bodyGenes K", or 0 when there is none; then the
         * task's comment line, if there is one. The next line that is no comment is left unread.
         */
        private int readBodyGenes() throws IOException, InputFileException {
            taskLine = lineNumber + 1;
            String line = nextComment();
            if (line == null) {
                return 0;
            }
            if (TaskLine.isTaskLine(line.substring(1).strip())) {
                readTask(line);
                return 0;
            }
            bodyGenesLine = lineNumber;
            String[] words = WHITE_SPACE.split(line.substring(1).strip());
            Long count = words.length == 2 && words[0].equals(BODY_GENES) ? Numbers.integer(words[1]) : null;
            if (count == null || count < 1 || count > MAX_GENOTYPE) {
                throw error("a fourth header comment line must be '#   " + BODY_GENES + " N' (the body genes after "
                        + "the weights) or '#   " + TaskLine.text(Task.JUMP) + "' (the task's), found '"
                        + Numbers.excerpt(line) + "'");
            }
            taskLine = lineNumber + 1;
            String next = nextComment();
            if (next != null) {
                if (!TaskLine.isTaskLine(next.substring(1).strip())) {
                    throw error("the comment line after the body genes' must be the task's, '#   "
                            + TaskLine.text(Task.JUMP) + "', found '" + Numbers.excerpt(next) + "'");
                }
                readTask(next);
            }
            return (int) (long) count;
        }

        /** The next line if it is a comment (read), else null (left unread). */
        private String nextComment() throws IOException, InputFileException {
            reader.mark(1);
            int first = reader.read();
            reader.reset();
            if (first != '#') {
                return null;
            }
            String line = readLine();
            lineNumber++;
            return line;
        }

        private void readTask(String line) throws InputFileException {
            taskLine = lineNumber;
            taskStated = true;
            task = TaskLine.parse(file, lineNumber, line.substring(1).strip());
        }

        List<Entry> parse() throws IOException, InputFileException {
            for (int i = 0; i < 3; i++) {
                String line = next("the three comment lines of the header");
                if (i == 0) {
                    line = Numbers.withoutByteOrderMark(line);
                }
                if (!line.startsWith("#")) {
                    throw error("expected header comment line " + (i + 1) + " of 3 starting with '#', found '"
                            + Numbers.excerpt(line) + "'");
                }
            }
            int fileBodyGenes = readBodyGenes();
            int population = readSize("population size", MAX_POPULATION);
            int genotype = readSize("genotype size", MAX_GENOTYPE);
            if (!isSquare(genotype - fileBodyGenes)) {
                throw error(fileBodyGenes == 0
                        ? "genotype size " + genotype + " is not a square N x N (the brain is fully connected)"
                        : "genotype size " + genotype + " less its " + fileBodyGenes + " body genes is not a square "
                        + "N x N (the brain is fully connected)");
            }
            if (bodyGenes >= 0 && fileBodyGenes != bodyGenes) {
                if (fileBodyGenes == 0) {
                    throw error("holds no body genes, but these settings evolve the body and need " + bodyGenes
                            + " after the weights (" + settings + ")");
                }
                throw new InputFileException(file, bodyGenesLine, "holds " + fileBodyGenes + " body genes (an "
                        + "evolve-body run's), but these settings " + (bodyGenes == 0 ? "evolve no body (evolve-body="
                        + "false)" : "need " + bodyGenes + " (" + settings + ")"));
            }
            if (genotype != genomeLength) {
                throw error("genotype size " + genotype + " does not fit the animal's brain, which needs "
                        + genomeLength + " weights" + (settings.isEmpty() ? "" : " (" + settings + ")"));
            }
            List<Entry> entries = new ArrayList<>(population);
            for (int i = 0; i < population; i++) {
                String line = readLine();
                lineNumber++;
                if (line == null) {
                    throw error("truncated: the header announces " + population + " individuals, found " + i);
                }
                entries.add(readIndividual(line.strip(), genotype));
            }
            String extra;
            while ((extra = readLine()) != null) {
                lineNumber++;
                if (!extra.isBlank()) {
                    throw error("more individuals than the " + population + " the header announces");
                }
            }
            return entries;
        }

        private Entry readIndividual(String line, int genotype) throws InputFileException {
            if (line.isEmpty()) {
                throw error("empty line where an individual was expected");
            }
            String[] tokens = WHITE_SPACE.split(line);
            if (tokens.length != genotype + 1) {
                throw error("expected " + (genotype + 1) + " numbers (fitness and " + genotype
                        + " weights), found " + tokens.length);
            }
            double fitness = recordedFitness(file, lineNumber, tokens[0]);
            double[] genes = new double[genotype];
            for (int i = 0; i < genotype; i++) {
                genes[i] = gene(file, lineNumber, tokens[i + 1], i + 1);
            }
            return new Entry(fitness, new Genome(genes));
        }

        private int readSize(String what, int max) throws IOException, InputFileException {
            String line = next("the " + what).strip();
            Long value = Numbers.integer(line);
            if (value == null) {
                throw error(what + " is not a whole number: '" + Numbers.excerpt(line) + "'");
            }
            if (value < 1 || value > max) {
                throw error(what + " " + value + " is outside 1.." + max);
            }
            return (int) (long) value;
        }

        /**
         * The next line without its terminator ({@code \n}, {@code \r\n} or {@code \r}), or null at
         * the end. Unlike {@link BufferedReader#readLine} it gives up on a line too long to be an
         * individual, so junk without line breaks cannot exhaust memory.
         */
        private String readLine() throws IOException, InputFileException {
            StringBuilder line = new StringBuilder();
            int c = reader.read();
            if (c < 0) {
                return null;
            }
            while (c >= 0 && c != '\n' && c != '\r') {
                if (line.length() == MAX_LINE_CHARS) {
                    throw new InputFileException(file, lineNumber + 1, "line is longer than " + MAX_LINE_CHARS
                            + " characters; this is not a population file");
                }
                line.append((char) c);
                c = reader.read();
            }
            if (c == '\r') {
                reader.mark(1);
                if (reader.read() != '\n') {
                    reader.reset();
                }
            }
            return line.toString();
        }

        private String next(String expected) throws IOException, InputFileException {
            String line = readLine();
            lineNumber++;
            if (line == null) {
                throw error(lineNumber == 1 ? "file is empty" : "truncated: expected " + expected);
            }
            return line;
        }

        private InputFileException error(String problem) {
            return new InputFileException(file, lineNumber, problem);
        }
    }

    /**
     * A recorded fitness as every file of genomes reads one ({@code file}'s line {@code line}):
     * a finite decimal number, or {@code NaN} (the original wrote that for a vanished worm).
     */
    static double recordedFitness(Path file, int line, String token) throws InputFileException {
        return token.equals("NaN") ? Double.NaN : number(file, line, token, "fitness");
    }

    /**
     * Weight {@code position} (from 1) as every file of genomes reads one ({@code file}'s line
     * {@code line}): a finite decimal number in the range {@link Genome} allows.
     */
    static double gene(Path file, int line, String token, int position) throws InputFileException {
        double value = number(file, line, token, "weight " + position);
        String problem = Genome.geneProblem(value);
        if (problem != null) {
            throw new InputFileException(file, line, "weight " + position + " " + problem);
        }
        return value;
    }

    private static double number(Path file, int line, String token, String what) throws InputFileException {
        Double value = Numbers.decimal(token);
        if (value == null) {
            throw new InputFileException(file, line, what + " is not a finite decimal number: '"
                    + Numbers.excerpt(token) + "'");
        }
        return value;
    }

    private static boolean isSquare(int n) {
        try {
            Brain.sideOf(n);
            return true;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }
}
