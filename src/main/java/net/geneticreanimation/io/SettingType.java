package net.geneticreanimation.io;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;

/**
 * What values a {@link Setting} takes: how its text is checked and converted, how a value is
 * written back (so that it reads back to the same value), and the range shown in help. The one
 * place where a setting's range lives. Immutable and thread-safe.
 */
public sealed interface SettingType {
    /** The value of {@code text}, or an error {@code origin: key problem}. */
    Object parse(String key, String text, String origin) throws InvalidSettingException;

    /** The text that reads back to {@code value}. */
    String format(Object value);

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
    record Whole(long min, long max) implements SettingType {
        @Override
        public Object parse(String key, String text, String origin) throws InvalidSettingException {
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
        public String format(Object value) {
            return Integer.toString((Integer) value);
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
    record Seed() implements SettingType {
        @Override
        public Object parse(String key, String text, String origin) throws InvalidSettingException {
            try {
                return Long.parseLong(text);
            } catch (NumberFormatException e) {
                throw invalid(origin, key + " must be a whole number that fits in 64 bits, was '"
                        + Numbers.excerpt(text) + "'");
            }
        }

        @Override
        public String format(Object value) {
            return Long.toString((Long) value);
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
    record Decimal(double min, double max) implements SettingType {
        @Override
        public Object parse(String key, String text, String origin) throws InvalidSettingException {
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
        public String format(Object value) {
            return Double.toString((Double) value);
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
    record Flag() implements SettingType {
        @Override
        public Object parse(String key, String text, String origin) throws InvalidSettingException {
            return switch (text) {
                case "true" -> true;
                case "false" -> false;
                default -> throw invalid(origin, key + " must be true or false, was '" + Numbers.excerpt(text) + "'");
            };
        }

        @Override
        public String format(Object value) {
            return Boolean.toString((Boolean) value);
        }

        @Override
        public String range() {
            return "true or false";
        }
    }

    /**
     * One of a fixed set of named values, or (when {@code list}) a comma-separated list of
     * them, each at most once, in the order given. The values are of type {@code E}.
     */
    record Named<E>(List<E> values, Function<E, String> name, boolean list) implements SettingType {
        public Named {
            values = List.copyOf(values);
        }

        /** One of {@code values}. */
        public static <E> Named<E> one(List<E> values, Function<E, String> name) {
            return new Named<>(values, name, false);
        }

        /** A list of distinct {@code values}. */
        public static <E> Named<E> listOf(List<E> values, Function<E, String> name) {
            return new Named<>(values, name, true);
        }

        @Override
        public Object parse(String key, String text, String origin) throws InvalidSettingException {
            if (!list) {
                E value = byName(text);
                if (value == null) {
                    throw invalid(origin, key + " must be one of " + names() + ", was '" + Numbers.excerpt(text) + "'");
                }
                return value;
            }
            if (text.isBlank()) {
                throw invalid(origin, key + " must name at least one of " + names() + ", was empty");
            }
            List<E> chosen = new ArrayList<>();
            for (String part : text.split(",", -1)) {
                String item = part.strip();
                E value = byName(item);
                if (value == null) {
                    throw invalid(origin, key + " must list names from " + names() + ", separated by commas; '"
                            + Numbers.excerpt(item) + "' is none of them");
                }
                if (chosen.contains(value)) {
                    throw invalid(origin, key + " names '" + item + "' twice");
                }
                chosen.add(value);
            }
            return List.copyOf(chosen);
        }

        private E byName(String text) {
            for (E value : values) {
                if (name.apply(value).equals(text)) {
                    return value;
                }
            }
            return null;
        }

        private String names() {
            return String.join(", ", valueNames());
        }

        /** The values' names, in their order: what a list or check boxes offer. */
        public List<String> valueNames() {
            return values.stream().map(name).toList();
        }

        @Override
        @SuppressWarnings("unchecked")
        public String format(Object value) {
            if (!list) {
                return name.apply((E) value);
            }
            return String.join(",", ((List<E>) value).stream().map(name).toList());
        }

        @Override
        public String range() {
            return list ? "a comma-separated list of " + names() : "one of " + names();
        }
    }
}
