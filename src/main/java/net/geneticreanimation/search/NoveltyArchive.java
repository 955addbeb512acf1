package net.geneticreanimation.search;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import net.geneticreanimation.evolution.Genome;

/**
 * Novelty search's archive after a generation: the lives kept for their novelty (each with its
 * fitness, descriptor values and genome, in the order they entered), and the novelty of each
 * individual of that generation, which the next one is bred by. Immutable.
 *
 * <p>Its file ({@code archive-<g>.txt}) is text:
 * <pre>
 * # Novelty archive: lives kept for their novelty, and the novelty of the generation
 * format=novelty-1
 * descriptors=airborne,turns
 * genes=25
 * novelty=0.12,0.03,...   (one per individual of the generation, in population order)
 * members=N
 * 41.25 0.0125 -3.75 0.1 -0.98 ... (fitness, descriptor values, genes)
 * </pre>
 * every number as Java prints it.
 */
public final class NoveltyArchive {
    public static final String HEADER = "# Novelty archive: lives kept for their novelty, and the novelty of the generation";
    public static final String FORMAT = "novelty-1";

    /** A life kept. Immutable. */
    public record Member(double fitness, double[] values, Genome genome) {
        public Member {
            values = values.clone();
        }

        @Override
        public double[] values() {
            return values.clone();
        }
    }

    private final List<String> descriptors;
    private final List<Member> members;
    private final double[] novelty;

    public NoveltyArchive(List<String> descriptors, List<Member> members, double[] novelty) {
        this.descriptors = List.copyOf(descriptors);
        this.members = List.copyOf(members);
        this.novelty = novelty.clone();
    }

    public List<String> descriptors() {
        return descriptors;
    }

    /** The lives kept, in the order they entered. */
    public List<Member> members() {
        return members;
    }

    /** The novelty of each individual of the generation, in population order. */
    public double[] novelty() {
        return novelty.clone();
    }

    public String text() {
        StringBuilder text = new StringBuilder(HEADER).append('\n');
        text.append("format=").append(FORMAT).append('\n');
        text.append("descriptors=").append(String.join(",", descriptors)).append('\n');
        text.append("genes=").append(members.isEmpty() ? 0 : members.get(0).genome().length()).append('\n');
        text.append("novelty=").append(String.join(",", Arrays.stream(novelty).mapToObj(Double::toString).toList()))
                .append('\n');
        text.append("members=").append(members.size()).append('\n');
        for (Member member : members) {
            StringBuilder line = new StringBuilder().append(member.fitness());
            for (double v : member.values) {
                line.append(' ').append(v);
            }
            for (double gene : member.genome().genes()) {
                line.append(' ').append(gene);
            }
            text.append(line).append('\n');
        }
        return text.toString();
    }

    /** Reads an archive, refusing anything not in the format in one line naming file and line. */
    public static NoveltyArchive read(Path file) throws IOException {
        return parse(file, Files.readString(file, StandardCharsets.UTF_8));
    }

    /** As {@link #read}, from {@code text} said to be {@code file}'s. */
    public static NoveltyArchive parse(Path file, String text) {
        String[] lines = text.replace("\r\n", "\n").split("\n", -1);
        int[] at = {0};
        java.util.function.Function<String, String> value = key -> {
            if (at[0] >= lines.length || !lines[at[0]].startsWith(key + "=")) {
                throw new Archives.Unreadable(file, at[0] + 1, "expected " + key + "=...");
            }
            return lines[at[0]++].substring(key.length() + 1).trim();
        };
        if (lines.length == 0 || !lines[0].equals(HEADER)) {
            throw new Archives.Unreadable(file, 1, "is not a novelty archive: its first line must be \"" + HEADER + "\"");
        }
        at[0] = 1;
        String format = value.apply("format");
        if (!format.equals(FORMAT)) {
            throw new Archives.Unreadable(file, at[0], "format " + format + " is not " + FORMAT);
        }
        List<String> descriptors = List.of(value.apply("descriptors").split(",", -1));
        int genes = whole(file, at[0] + 1, value.apply("genes"));
        String noveltyText = value.apply("novelty");
        double[] novelty = noveltyText.isEmpty() ? new double[0] : numbers(file, at[0], noveltyText.split(",", -1));
        int count = whole(file, at[0] + 1, value.apply("members"));
        List<Member> members = new ArrayList<>(count);
        int d = descriptors.size();
        for (int m = 0; m < count; m++) {
            int line = at[0] + 1;
            if (at[0] >= lines.length || lines[at[0]].isBlank()) {
                throw new Archives.Unreadable(file, line, "missing: the file says " + count + " members and holds " + m);
            }
            String[] tokens = lines[at[0]++].trim().split("\\s+");
            if (tokens.length != 1 + d + genes) {
                throw new Archives.Unreadable(file, line, "a member has a fitness, " + d + " descriptor values and "
                        + genes + " genes: " + (1 + d + genes) + " numbers, not " + tokens.length);
            }
            double[] numbers = numbers(file, line, tokens);
            double[] genome = Arrays.copyOfRange(numbers, 1 + d, numbers.length);
            for (int g = 0; g < genome.length; g++) {
                String problem = Genome.geneProblem(genome[g]);
                if (problem != null) {
                    throw new Archives.Unreadable(file, line, "gene " + (g + 1) + " " + problem);
                }
            }
            members.add(new Member(numbers[0], Arrays.copyOfRange(numbers, 1, 1 + d), new Genome(genome)));
        }
        for (int i = at[0]; i < lines.length; i++) {
            if (!lines[i].isBlank()) {
                throw new Archives.Unreadable(file, i + 1, "more lines than the " + count + " members the file says");
            }
        }
        return new NoveltyArchive(descriptors, members, novelty);
    }

    private static int whole(Path file, int line, String text) {
        try {
            int value = Integer.parseInt(text);
            if (value >= 0) {
                return value;
            }
        } catch (NumberFormatException e) {
            // worded below
        }
        throw new Archives.Unreadable(file, line, "must be a whole number of at least 0, was \"" + text + "\"");
    }

    private static double[] numbers(Path file, int line, String[] tokens) {
        double[] numbers = new double[tokens.length];
        for (int i = 0; i < tokens.length; i++) {
            try {
                numbers[i] = Double.parseDouble(tokens[i].trim());
            } catch (NumberFormatException e) {
                throw new Archives.Unreadable(file, line, "not a number: \"" + tokens[i] + "\"");
            }
            if (!Double.isFinite(numbers[i])) {
                throw new Archives.Unreadable(file, line, "a number must be finite, was " + tokens[i]);
            }
        }
        return numbers;
    }
}
