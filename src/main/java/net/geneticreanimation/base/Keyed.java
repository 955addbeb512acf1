package net.geneticreanimation.base;

import java.util.Arrays;
import java.util.Collection;
import java.util.List;
import java.util.Optional;
import java.util.function.Function;

/**
 * A value that settings files and the command line name by a key, such as a joint kind
 * ({@code servo}) or a setting ({@code lifespan}): the one lookup of a value by its key, and the
 * one listing of keys for help texts and error messages. Implementations are immutable.
 */
public interface Keyed {
    /** The name settings files and the command line use. */
    String key();

    /** The value of {@code values} whose key is {@code key}, if any. */
    static <E extends Keyed> Optional<E> byKey(Collection<E> values, String key) {
        return values.stream().filter(value -> value.key().equals(key)).findFirst();
    }

    /** The constant of the enum {@code type} whose key is {@code key}, if any. */
    static <E extends Enum<E> & Keyed> Optional<E> byKey(Class<E> type, String key) {
        return byKey(Arrays.asList(type.getEnumConstants()), key);
    }

    /** The keys of {@code values}, in their order, separated by commas: "original, servo, muscle". */
    static String keys(Collection<? extends Keyed> values) {
        return String.join(", ", values.stream().map(Keyed::key).toList());
    }

    /**
     * Each value as "key (what it is)", {@code describe} giving the part in brackets, separated by
     * commas and the last by {@code last} (such as " or "), for a help text that lists them.
     */
    static <E extends Keyed> String described(List<E> values, Function<E, String> describe, String last) {
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < values.size(); i++) {
            E value = values.get(i);
            text.append(i == 0 ? "" : i == values.size() - 1 ? last : ", ")
                    .append(value.key()).append(" (").append(describe.apply(value)).append(')');
        }
        return text.toString();
    }
}
