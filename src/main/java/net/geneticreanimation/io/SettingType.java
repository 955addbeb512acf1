package net.geneticreanimation.io;

import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.creature.Terrain;

/**
 * What values a {@link Setting} takes: how its text is checked and converted, how a value is
 * written back (so that it reads back to the same value), and the range shown in help. The one
 * place where a setting's range lives. Immutable and thread-safe.
 *
 * @param <T> the type of the values
 */
public sealed interface SettingType<T> {
    /** The value of {@code text}, or an error {@code origin: key problem}. */
    T parse(String key, String text, String origin) throws InvalidSettingException;

    /** The text that reads back to {@code value}. */
    String format(T value);

    /** The allowed values, for help texts, e.g. {@code 2..12}. */
    String range();

    /** The type a command-line option of this setting is converted to before it is checked here. */
    default Class<?> optionType() {
        return String.class;
    }

    static InvalidSettingException invalid(String origin, String problem) {
        return new InvalidSettingException(origin, problem);
    }

    /** A whole number in {@code min..max}. */
    record Whole(long min, long max) implements SettingType<Integer> {
        @Override
        public Integer parse(String key, String text, String origin) throws InvalidSettingException {
            Long number = Numbers.integer(text);
            if (number == null) {
                throw invalid(origin, key + " must be a whole number, was '" + Numbers.excerpt(text) + "'");
            }
            if (number < min || number > max) {
                throw invalid(origin, key + " must be in " + range() + ", was " + number);
            }
            return (int) (long) number;
        }

        @Override
        public String format(Integer value) {
            return Integer.toString(value);
        }

        @Override
        public String range() {
            return min + ".." + max;
        }

        @Override
        public Class<?> optionType() {
            return Integer.class;
        }
    }

    /** Any 64-bit whole number. */
    record Seed() implements SettingType<Long> {
        @Override
        public Long parse(String key, String text, String origin) throws InvalidSettingException {
            try {
                return Long.parseLong(text);
            } catch (NumberFormatException e) {
                throw invalid(origin, key + " must be a whole number that fits in 64 bits, was '"
                        + Numbers.excerpt(text) + "'");
            }
        }

        @Override
        public String format(Long value) {
            return Long.toString(value);
        }

        @Override
        public String range() {
            return "any 64-bit whole number";
        }

        @Override
        public Class<?> optionType() {
            return Long.class;
        }
    }

    /** A finite decimal in {@code [min, max]}, written as Java prints doubles so that it reads back exactly. */
    record Decimal(double min, double max) implements SettingType<Double> {
        @Override
        public Double parse(String key, String text, String origin) throws InvalidSettingException {
            Double number = Numbers.decimal(text);
            if (number == null) {
                throw invalid(origin, key + " must be a finite decimal number, was '" + Numbers.excerpt(text) + "'");
            }
            if (number < min || number > max) {
                throw invalid(origin, key + " must be in " + range() + ", was " + number);
            }
            return number;
        }

        @Override
        public String format(Double value) {
            return Double.toString(value);
        }

        @Override
        public String range() {
            return "[" + min + ", " + max + "]";
        }

        @Override
        public Class<?> optionType() {
            return Double.class;
        }
    }

    /** {@code true} or {@code false}. */
    record Flag() implements SettingType<Boolean> {
        @Override
        public Boolean parse(String key, String text, String origin) throws InvalidSettingException {
            return switch (text) {
                case "true" -> true;
                case "false" -> false;
                default -> throw invalid(origin, key + " must be true or false, was '" + Numbers.excerpt(text) + "'");
            };
        }

        @Override
        public String format(Boolean value) {
            return Boolean.toString(value);
        }

        @Override
        public String range() {
            return "true or false";
        }
    }

    /**
     * One of a fixed set of named values, or (when {@code list}) a comma-separated list of
     * them, each at most once, in the order given. The values are of type {@code E}; a value
     * of the setting is of type {@code T}: {@code E}, or a list of {@code E}.
     */
    record Named<E extends Keyed, T>(List<E> values, boolean list) implements SettingType<T> {
        public Named {
            values = List.copyOf(values);
        }

        /** One of {@code values}. */
        public static <E extends Keyed> Named<E, E> one(List<E> values) {
            return new Named<>(values, false);
        }

        /** A list of distinct {@code values}. */
        public static <E extends Keyed> Named<E, List<E>> listOf(List<E> values) {
            return new Named<>(values, true);
        }

        @Override
        @SuppressWarnings("unchecked") // one() and listOf() tie T to E or List<E>, as list says
        public T parse(String key, String text, String origin) throws InvalidSettingException {
            if (!list) {
                return (T) Keyed.byKey(values, text).orElseThrow(() -> invalid(origin, key + " must be one of "
                        + names() + ", was '" + Numbers.excerpt(text) + "'"));
            }
            if (text.isBlank()) {
                throw invalid(origin, key + " must name at least one of " + names() + ", was empty");
            }
            List<E> chosen = new ArrayList<>();
            for (String part : text.split(",", -1)) {
                String item = part.strip();
                E value = Keyed.byKey(values, item).orElseThrow(() -> invalid(origin, key + " must list names from "
                        + names() + ", separated by commas; '" + Numbers.excerpt(item) + "' is none of them"));
                if (chosen.contains(value)) {
                    throw invalid(origin, key + " names '" + item + "' twice");
                }
                chosen.add(value);
            }
            return (T) List.copyOf(chosen);
        }

        private String names() {
            return Keyed.keys(values);
        }

        /** The values' names, in their order: what a list or check boxes offer. */
        public List<String> valueNames() {
            return values.stream().map(Keyed::key).toList();
        }

        @Override
        public String format(T value) {
            if (!list) {
                return ((Keyed) value).key();
            }
            return String.join(",", ((List<?>) value).stream().map(item -> ((Keyed) item).key()).toList());
        }

        @Override
        public String range() {
            return list ? "a comma-separated list of " + names() : "one of " + names();
        }
    }

    /**
     * A body: {@code worm} (the built-in worm of the {@code segments} setting), the name of a
     * shipped body, the path of a body file, or a whole body written inline, as run files keep
     * it ({@link BodyFile#inline}). A body file's problem names its own file and line.
     */
    record Body() implements SettingType<BodyDefinition> {
        @Override
        public BodyDefinition parse(String key, String text, String origin) throws InvalidSettingException {
            if (text.equals("worm")) {
                return BodyDefinition.WORM;
            }
            if (BodyFile.SHIPPED.contains(text)) {
                return BodyFile.shipped(text);
            }
            if (BodyFile.isInline(text)) {
                return BodyFile.parseInline(text, origin);
            }
            if (text.isBlank()) {
                throw invalid(origin, key + " must name a body (" + range() + "), was empty");
            }
            Path file;
            try {
                file = Path.of(text);
            } catch (InvalidPathException e) {
                throw invalid(origin, key + " must be a shipped body (" + String.join(", ", BodyFile.SHIPPED)
                        + ") or a body file, was '" + Numbers.excerpt(text) + "'");
            }
            if (!text.endsWith(".body") && !Files.exists(file)) {
                throw invalid(origin, key + " must be a shipped body (" + String.join(", ", BodyFile.SHIPPED)
                        + ") or a body file, was '" + Numbers.excerpt(text) + "'");
            }
            try {
                return BodyFile.read(file);
            } catch (InputFileException e) {
                throw new InvalidSettingException(e.file() + (e.line() > 0 ? ":" + e.line() : ""), e.problem());
            }
        }

        @Override
        public String format(BodyDefinition value) {
            return value.isWorm() ? "worm" : BodyFile.inline(value);
        }

        @Override
        public String range() {
            return String.join(", ", BodyFile.SHIPPED) + " or a .body file";
        }
    }
    /**
     * A terrain: {@code flat} (the original's ground), the name of a shipped terrain, the path of a
     * terrain file, or a whole terrain written inline, as run files keep it
     * ({@link TerrainFile#inline}). A terrain file's problem names its own file and line.
     */
    record Ground() implements SettingType<Terrain> {
        @Override
        public Terrain parse(String key, String text, String origin) throws InvalidSettingException {
            if (TerrainFile.SHIPPED.contains(text)) {
                return TerrainFile.shipped(text);
            }
            if (TerrainFile.isInline(text)) {
                return TerrainFile.parseInline(text, origin);
            }
            if (text.isBlank()) {
                throw invalid(origin, key + " must name a terrain (" + range() + "), was empty");
            }
            Path file;
            try {
                file = Path.of(text);
            } catch (InvalidPathException e) {
                file = null;
            }
            if (file == null || (!text.endsWith(".terrain") && !Files.exists(file))) {
                throw invalid(origin, key + " must be a shipped terrain (" + String.join(", ", TerrainFile.SHIPPED)
                        + ") or a terrain file, was '" + Numbers.excerpt(text) + "'");
            }
            try {
                return TerrainFile.read(file);
            } catch (InputFileException e) {
                throw new InvalidSettingException(e.file() + (e.line() > 0 ? ":" + e.line() : ""), e.problem());
            }
        }

        @Override
        public String format(Terrain value) {
            return value.isFlat() ? "flat" : TerrainFile.inline(value);
        }

        @Override
        public String range() {
            return String.join(", ", TerrainFile.SHIPPED) + " or a .terrain file";
        }
    }
}
