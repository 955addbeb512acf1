package net.geneticreanimation.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.base.Keyed;

/**
 * The body file: a body as lines of text (docs/bodies.md). Blank lines and lines starting with
 * {@code #} are skipped; every other line is one of
 *
 * <pre>
 * part NAME WIDTH HEIGHT X Y [angle A] [density D]
 * joint NAME PART-A PART-B X Y [drive DRIVE] [limits LOWER UPPER]
 * track PART
 * </pre>
 *
 * with lengths in pixels (y down, the ground's top at y = 190), angles in radians in the
 * original's sense, the density relative to the worm's segments. A body's name is its file's
 * without {@code .body}. Every problem is reported as {@code file:line: problem}. A run's
 * {@code run.properties} keeps the whole body on one line, {@link #inline}: its name, a colon,
 * and its lines joined by "; ". Thread-safe.
 */
public final class BodyFile {
    /** The bodies shipped in config/bodies (and in the jar), by name. */
    public static final List<String> SHIPPED = List.of("worm", "snake-12", "quadruped", "biped", "starfish");
    public static final Parameter BODY = Parameter.typed("body", "worm", "BODY",
            "The animal: worm (the original's, as many segments long as the segments setting says), a shipped "
            + "body (" + String.join(", ", SHIPPED.subList(1, SHIPPED.size()))
            + ") or the path of a body file of your own (docs/bodies.md). A run's files keep the whole body, so "
            + "the run replays even after the file changes.");
    /** A body file is a few lines; anything far larger is not one. */
    public static final long MAX_BYTES = 64 * 1024;
    private static final String RESOURCES = "/net/geneticreanimation/bodies/";

    private BodyFile() {
    }

    /** The body in {@code file}, named after it. */
    public static BodyDefinition read(Path file) throws InputFileException {
        List<String> lines = DefinitionText.readLines(file, MAX_BYTES, "body file");
        return parse(DefinitionText.nameOf(file, ".body", "body"), lines,
                (line, problem) -> new InputFileException(file, line, problem));
    }

    /** The shipped body {@code name}, one of {@link #SHIPPED}. */
    public static BodyDefinition shipped(String name) {
        if (!SHIPPED.contains(name)) {
            throw new IllegalArgumentException("no shipped body " + name);
        }
        return parse(name, DefinitionText.shippedLines(RESOURCES + name + ".body", "body", name),
                (line, problem) -> new IllegalStateException("shipped body " + name + ":" + line + ": " + problem));
    }

    /**
     * Whether {@code text} is a body written {@link #inline}: a name, a colon and lines joined by
     * "; " (every body has at least three lines, so a file named like {@code colon: name.body},
     * which holds no ';', is a file's name).
     */
    public static boolean isInline(String text) {
        return DefinitionText.INLINE.matcher(text).matches() && text.indexOf(';') >= 0;
    }

    /**
     * The body file that the {@code body} setting's {@code text} names, if it names one: not
     * {@code worm}, a shipped body, a body written inline or nothing (the setting's check says
     * whether the file is there and a body).
     */
    public static Optional<Path> pathIn(String text) {
        if (text.equals("worm") || SHIPPED.contains(text) || isInline(text) || text.isBlank()) {
            return Optional.empty();
        }
        try {
            return Optional.of(Path.of(text));
        } catch (java.nio.file.InvalidPathException e) {
            return Optional.empty();
        }
    }

    /** The body written {@link #inline} in {@code text}; a problem names its line of the definition. */
    public static BodyDefinition parseInline(String text, String origin) throws InvalidSettingException {
        String name = DefinitionText.inlineName(text);
        return parse(name, DefinitionText.inlineLines(text), (line, problem) -> new InvalidSettingException(origin,
                "body " + name + ", line " + line + " of its definition: " + problem));
    }

    /** {@code body} as the lines of a body file. */
    public static String format(BodyDefinition body) {
        return DefinitionText.format(lines(body));
    }

    /** {@code body} on one line, as {@code run.properties} keeps it: "name: line; line; ...". */
    public static String inline(BodyDefinition body) {
        return DefinitionText.inline(body.name(), lines(body));
    }

    private static List<String> lines(BodyDefinition body) {
        List<String> lines = new ArrayList<>();
        for (BodyDefinition.Part part : body.parts()) {
            StringBuilder line = new StringBuilder("part ").append(part.name()).append(' ').append(Numbers.shortest(part.widthPx()))
                    .append(' ').append(Numbers.shortest(part.heightPx())).append(' ').append(Numbers.shortest(part.xPx())).append(' ')
                    .append(Numbers.shortest(part.yPx()));
            if (part.angle() != 0) {
                line.append(" angle ").append(Numbers.shortest(part.angle()));
            }
            if (part.density() != 1) {
                line.append(" density ").append(Numbers.shortest(part.density()));
            }
            lines.add(line.toString());
        }
        for (BodyDefinition.Joint joint : body.joints()) {
            StringBuilder line = new StringBuilder("joint ").append(joint.name()).append(' ')
                    .append(body.part(joint.partA()).name()).append(' ').append(body.part(joint.partB()).name())
                    .append(' ').append(Numbers.shortest(joint.xPx())).append(' ').append(Numbers.shortest(joint.yPx()));
            joint.drive().ifPresent(drive -> line.append(" drive ").append(drive.key()));
            joint.limits().ifPresent(limits -> line.append(" limits ").append(Numbers.shortest(limits.lower())).append(' ')
                    .append(Numbers.shortest(limits.upper())));
            lines.add(line.toString());
        }
        lines.add("track " + body.part(body.tracked()).name());
        return lines;
    }

    private static <E extends Exception> BodyDefinition parse(String name, List<String> lines, LineProblems<E> problems)
            throws E {
        List<BodyDefinition.Part> parts = new ArrayList<>();
        List<Integer> partLines = new ArrayList<>();
        List<BodyDefinition.Joint> joints = new ArrayList<>();
        List<Integer> jointLines = new ArrayList<>();
        int tracked = -1;
        int trackLine = 0;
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
                case "part" -> {
                    if (parts.size() == BodyDefinition.MAX_PARTS) {
                        throw problems.at(lineNumber, "a body has at most " + BodyDefinition.MAX_PARTS
                                + " parts: every part adds sensors, a joint and outputs to the brain, and the "
                                + "program is measured up to that size (docs/bodies.md)");
                    }
                    parts.add(part(words, lineNumber, problems));
                    partLines.add(lineNumber);
                }
                case "joint" -> {
                    joints.add(joint(words, parts, lineNumber, problems));
                    jointLines.add(lineNumber);
                }
                case "track" -> {
                    if (words.length != 2) {
                        throw problems.at(lineNumber, "a track line is 'track PART'");
                    }
                    if (tracked >= 0) {
                        throw problems.at(lineNumber, "a second track line (the first is line " + trackLine + ")");
                    }
                    tracked = partOf(words[1], parts, lineNumber, problems);
                    trackLine = lineNumber;
                }
                default -> throw problems.at(lineNumber, "'" + Numbers.excerpt(words[0])
                        + "' is no kind of line: a body file has part, joint and track lines");
            }
        }
        if (parts.isEmpty()) {
            throw problems.at(0, "has no part lines: a body needs at least " + BodyDefinition.MIN_PARTS + " parts");
        }
        if (tracked < 0) {
            throw problems.at(0, "has no track line: 'track PART' names the part whose travel is the fitness");
        }
        Optional<BodyDefinition.Problem> problem = BodyDefinition.problem(name, parts, joints, tracked);
        if (problem.isPresent()) {
            BodyDefinition.Problem found = problem.get();
            int line = switch (found.element()) {
                case PART -> partLines.get(Math.min(found.index(), partLines.size() - 1));
                case JOINT -> jointLines.get(found.index());
                case TRACK -> trackLine;
                case BODY -> 0;
            };
            String message = found.message();
            if (found.element() == BodyDefinition.Problem.Element.PART
                    && message.contains("is not joined") && joints.size() < parts.size() - 1) {
                message += "; it has " + joints.size() + (joints.size() == 1 ? " joint" : " joints") + " for "
                        + parts.size() + " parts, needs " + (parts.size() - 1);
            }
            throw problems.at(line, message);
        }
        return new BodyDefinition(name, parts, joints, tracked);
    }

    private static <E extends Exception> BodyDefinition.Part part(String[] words, int line, LineProblems<E> problems)
            throws E {
        if (words.length < 6) {
            throw problems.at(line, "a part line is 'part NAME WIDTH HEIGHT X Y [angle A] [density D]'");
        }
        double width = number(words[2], "width", line, problems);
        double height = number(words[3], "height", line, problems);
        double x = number(words[4], "x", line, problems);
        double y = number(words[5], "y", line, problems);
        double angle = 0;
        double density = 1;
        boolean angleSeen = false;
        boolean densitySeen = false;
        for (int k = 6; k < words.length; k += 2) {
            String key = words[k];
            if (k + 1 >= words.length) {
                throw problems.at(line, "'" + Numbers.excerpt(key) + "' needs a value after it");
            }
            switch (key) {
                case "angle" -> {
                    if (angleSeen) {
                        throw problems.at(line, "angle is given twice");
                    }
                    angle = number(words[k + 1], "angle", line, problems);
                    angleSeen = true;
                }
                case "density" -> {
                    if (densitySeen) {
                        throw problems.at(line, "density is given twice");
                    }
                    density = number(words[k + 1], "density", line, problems);
                    densitySeen = true;
                }
                default -> throw problems.at(line, "'" + Numbers.excerpt(key)
                        + "' is not something a part has: angle or density");
            }
        }
        return new BodyDefinition.Part(words[1], width, height, x, y, angle, density);
    }

    private static <E extends Exception> BodyDefinition.Joint joint(String[] words, List<BodyDefinition.Part> parts,
                                                                   int line, LineProblems<E> problems) throws E {
        if (words.length < 6) {
            throw problems.at(line, "a joint line is 'joint NAME PART-A PART-B X Y [drive DRIVE] [limits LOWER UPPER]'");
        }
        int a = partOf(words[2], parts, line, problems);
        int b = partOf(words[3], parts, line, problems);
        double x = number(words[4], "x", line, problems);
        double y = number(words[5], "y", line, problems);
        Optional<JointKind> drive = Optional.empty();
        Optional<BodyDefinition.AngleLimits> limits = Optional.empty();
        int k = 6;
        while (k < words.length) {
            switch (words[k]) {
                case "drive" -> {
                    if (drive.isPresent()) {
                        throw problems.at(line, "drive is given twice");
                    }
                    if (k + 1 >= words.length) {
                        throw problems.at(line, "drive needs a name after it: " + Keyed.keys(List.of(JointKind.values())));
                    }
                    String key = words[k + 1].toLowerCase(Locale.ROOT);
                    drive = Keyed.byKey(JointKind.class, key);
                    if (drive.isEmpty()) {
                        throw problems.at(line, "there is no drive '" + Numbers.excerpt(words[k + 1]) + "'; the drives are "
                                + Keyed.keys(List.of(JointKind.values())));
                    }
                    k += 2;
                }
                case "limits" -> {
                    if (limits.isPresent()) {
                        throw problems.at(line, "limits are given twice");
                    }
                    if (k + 2 >= words.length) {
                        throw problems.at(line, "limits needs two angles after it, LOWER UPPER in radians");
                    }
                    limits = Optional.of(new BodyDefinition.AngleLimits(
                            number(words[k + 1], "lower limit", line, problems),
                            number(words[k + 2], "upper limit", line, problems)));
                    k += 3;
                }
                default -> throw problems.at(line, "'" + Numbers.excerpt(words[k])
                        + "' is not something a joint has: drive or limits");
            }
        }
        return new BodyDefinition.Joint(words[1], a, b, x, y, drive, limits);
    }

    private static <E extends Exception> int partOf(String name, List<BodyDefinition.Part> parts, int line,
                                                    LineProblems<E> problems) throws E {
        for (int i = 0; i < parts.size(); i++) {
            if (parts.get(i).name().equals(name)) {
                return i;
            }
        }
        throw problems.at(line, "there is no part '" + Numbers.excerpt(name) + "' above this line");
    }

    private static <E extends Exception> double number(String text, String what, int line, LineProblems<E> problems)
            throws E {
        Double value = Numbers.decimal(text);
        if (value == null) {
            throw problems.at(line, what + " must be a finite decimal number, was '"
                    + Numbers.excerpt(text) + "'");
        }
        return value;
    }
}
