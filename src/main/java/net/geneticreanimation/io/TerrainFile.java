package net.geneticreanimation.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.TerrainFeature;

/**
 * The terrain file: the ground as lines of text (docs/terrains.md). Blank lines and lines
 * starting with {@code #} are skipped; every other line is one of
 *
 * <pre>
 * seed N
 * point X Y
 * GENERATOR NAME VALUE NAME VALUE ...
 * </pre>
 *
 * with lengths in pixels (y down, the original ground's top at y = 190) and the generators and
 * their values those {@link TerrainFeature} declares. A terrain's name is its file's without
 * {@code .terrain}. Every problem is reported as {@code file:line: problem}. A run's
 * {@code run.properties} keeps the whole terrain on one line, {@link #inline}: its name, a colon,
 * and its lines joined by "; ". Thread-safe.
 */
public final class TerrainFile {
    /** The terrains shipped in config/terrains (and in the jar), by name; flat is the original's ground. */
    public static final List<String> SHIPPED = List.of("flat", "hills", "rough", "steps-up", "stairs-down", "gaps",
            "hurdles", "slope-up", "slope-down");
    public static final Parameter TERRAIN = Parameter.typed("terrain", "flat", "TERRAIN",
            "The ground: flat (the original's), a shipped terrain (" + String.join(", ", SHIPPED.subList(1,
            SHIPPED.size())) + ") or the path of a terrain file of your own (docs/terrains.md). A run's files keep"
            + " the whole terrain.");
    /** A terrain file is a few lines, or a few thousand points; anything far larger is not one. */
    public static final long MAX_BYTES = 1024 * 1024;
    private static final String RESOURCES = "/net/geneticreanimation/terrains/";

    private TerrainFile() {
    }

    /** The terrain in {@code file}, named after it. */
    public static Terrain read(Path file) throws InputFileException {
        List<String> lines = DefinitionText.readLines(file, MAX_BYTES, "terrain file");
        return parse(DefinitionText.nameOf(file, ".terrain", "terrain"), lines,
                (line, problem) -> new InputFileException(file, line, problem));
    }

    /** The shipped terrain {@code name}, one of {@link #SHIPPED}. */
    public static Terrain shipped(String name) {
        if (name.equals("flat")) {
            return Terrain.FLAT;
        }
        if (!SHIPPED.contains(name)) {
            throw new IllegalArgumentException("no shipped terrain " + name);
        }
        return parse(name, DefinitionText.shippedLines(RESOURCES + name + ".terrain", "terrain", name),
                (line, problem) -> new IllegalStateException("shipped terrain " + name + ":" + line + ": " + problem));
    }

    /** Whether {@code text} is a terrain written {@link #inline}. */
    public static boolean isInline(String text) {
        return DefinitionText.INLINE.matcher(text).matches();
    }

    /** The terrain written {@link #inline} in {@code text}; a problem names its line of the definition. */
    public static Terrain parseInline(String text, String origin) throws InvalidSettingException {
        String name = DefinitionText.inlineName(text);
        return parse(name, DefinitionText.inlineLines(text), (line, problem) ->
                new InvalidSettingException(origin, "terrain " + name + ", line " + line + " of its definition: "
                        + problem));
    }

    /** {@code terrain} as the lines of a terrain file. */
    public static String format(Terrain terrain) {
        return DefinitionText.format(lines(terrain));
    }

    /** {@code terrain} on one line, as {@code run.properties} keeps it: "name: line; line; ...". */
    public static String inline(Terrain terrain) {
        return DefinitionText.inline(terrain.name(), lines(terrain));
    }

    private static List<String> lines(Terrain terrain) {
        List<String> lines = new ArrayList<>();
        lines.add("seed " + terrain.seed());
        for (Terrain.Point p : terrain.points()) {
            lines.add("point " + Numbers.shortest(p.xPx()) + " " + Numbers.shortest(p.yPx()));
        }
        for (Terrain.Feature feature : terrain.features()) {
            StringBuilder line = new StringBuilder(feature.kind().key());
            for (int i = 0; i < feature.values().size(); i++) {
                line.append(' ').append(feature.kind().parameters().get(i).key()).append(' ')
                        .append(Numbers.shortest(feature.values().get(i)));
            }
            lines.add(line.toString());
        }
        return lines;
    }

    private static <E extends Exception> Terrain parse(String name, List<String> lines, LineProblems<E> problems)
            throws E {
        Long seed = null;
        int seedLine = 0;
        List<Terrain.Point> points = new ArrayList<>();
        List<Integer> pointLines = new ArrayList<>();
        List<Terrain.Feature> features = new ArrayList<>();
        List<Integer> featureLines = new ArrayList<>();
        for (int n = 0; n < lines.size(); n++) {
            int lineNumber = n + 1;
            String line = n == 0 ? Numbers.withoutByteOrderMark(lines.get(n)) : lines.get(n);
            String trimmed = line.strip();
            if (trimmed.isEmpty() || trimmed.startsWith("#")) {
                continue;
            }
            if (!trimmed.chars().allMatch(c -> c >= 0x20 && c < 0x7f || c == '\t')) {
                throw problems.at(lineNumber, "holds a character that is not printable ASCII");
            }
            String[] words = trimmed.split("\\s+");
            switch (words[0]) {
                case "seed" -> {
                    if (seed != null) {
                        throw problems.at(lineNumber, "a second seed line (the first is line " + seedLine + ")");
                    }
                    Long value = words.length == 2 ? Numbers.integer(words[1]) : null;
                    if (value == null) {
                        throw problems.at(lineNumber, "a seed line is 'seed N', N a whole number");
                    }
                    seed = value;
                    seedLine = lineNumber;
                }
                case "point" -> {
                    if (points.size() == Terrain.MAX_POINTS) {
                        throw problems.at(lineNumber, "more than " + Terrain.MAX_POINTS
                                + " points, the most a terrain may have");
                    }
                    if (words.length != 3) {
                        throw problems.at(lineNumber, "a point line is 'point X Y', in pixels");
                    }
                    points.add(new Terrain.Point(number(words[1], "x", lineNumber, problems),
                            number(words[2], "y", lineNumber, problems)));
                    pointLines.add(lineNumber);
                }
                default -> {
                    features.add(feature(words, lineNumber, problems));
                    featureLines.add(lineNumber);
                }
            }
        }
        if (points.isEmpty() && features.isEmpty()) {
            throw problems.at(0, "has no point or generator lines: a terrain needs at least one (docs/terrains.md)");
        }
        long chosen = seed == null ? 1 : seed;
        Terrain.Problem problem = Terrain.problem(chosen, points, features);
        if (problem != null) {
            int line = problem.point() >= 0 ? pointLines.get(problem.point())
                    : problem.feature() >= 0 ? featureLines.get(problem.feature()) : 0;
            throw problems.at(line, problem.message());
        }
        return Terrain.of(name, chosen, points, features);
    }

    private static <E extends Exception> double number(String word, String what, int line, LineProblems<E> problems)
            throws E {
        Double value = Numbers.decimal(word);
        if (value == null || !Double.isFinite(value)) {
            throw problems.at(line, what + " must be a finite number, was '" + Numbers.excerpt(word) + "'");
        }
        return value;
    }

    private static <E extends Exception> Terrain.Feature feature(String[] words, int line, LineProblems<E> problems)
            throws E {
        TerrainFeature kind = Keyed.byKey(TerrainFeature.class, words[0]).orElseThrow(() -> problems.at(line, "'"
                + Numbers.excerpt(words[0]) + "' is no kind of line: a terrain file has seed, point and generator"
                + " lines, the generators being " + Keyed.keys(List.of(TerrainFeature.values()))));
        List<TerrainFeature.Parameter> parameters = kind.parameters();
        Double[] values = new Double[parameters.size()];
        if (words.length % 2 != 1) {
            throw problems.at(line, kind.key() + " takes NAME VALUE pairs; '" + Numbers.excerpt(words[words.length - 1])
                    + "' has no value");
        }
        for (int w = 1; w < words.length; w += 2) {
            int index = -1;
            for (int i = 0; i < parameters.size(); i++) {
                if (parameters.get(i).key().equals(words[w])) {
                    index = i;
                }
            }
            if (index < 0) {
                throw problems.at(line, kind.key() + " has no value '" + Numbers.excerpt(words[w]) + "'; its values are "
                        + String.join(", ", parameters.stream().map(TerrainFeature.Parameter::key).toList()));
            }
            if (values[index] != null) {
                throw problems.at(line, kind.key() + " gives " + words[w] + " twice");
            }
            TerrainFeature.Parameter parameter = parameters.get(index);
            double value = number(words[w + 1], kind.key() + " " + parameter.key(), line, problems);
            if (!(value >= parameter.min() && value <= parameter.max())) {
                throw problems.at(line, kind.key() + " " + parameter.key() + " must be in [" + Numbers.shortest(parameter.min())
                        + ", " + Numbers.shortest(parameter.max()) + "], was " + Numbers.shortest(value));
            }
            if (parameter.whole() && value != Math.rint(value)) {
                throw problems.at(line, kind.key() + " " + parameter.key() + " must be a whole number, was " + value);
            }
            values[index] = value;
        }
        List<Double> all = new ArrayList<>();
        for (int i = 0; i < values.length; i++) {
            TerrainFeature.Parameter parameter = parameters.get(i);
            if (values[i] == null && parameter.required()) {
                throw problems.at(line, kind.key() + " needs a value '" + parameter.key() + "' (" + kind.key() + " "
                        + String.join(" ", parameters.stream().map(p -> p.key() + " N").toList()) + ")");
            }
            all.add(values[i] != null ? values[i] : parameter.defaultValue());
        }
        return new Terrain.Feature(kind, all);
    }
}
