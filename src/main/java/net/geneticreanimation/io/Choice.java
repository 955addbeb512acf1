package net.geneticreanimation.io;

import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.function.Function;
import net.geneticreanimation.base.Keyed;

/**
 * A named value of a layer below the settings that does not know {@link Keyed} (the evolution
 * package uses the JDK alone), such as a selection kind: its key, read off the value's own
 * declaration, and the value. A setting of such values lists them through {@link #all}, so the
 * declaration stays the only list. Immutable.
 *
 * @param <E> the type of the values
 */
public record Choice<E>(String key, E value) implements Keyed {
    public Choice {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(value, "value");
    }

    /** Every value of {@code values}, each under the key {@code key} gives it, in their order. */
    public static <E> List<Choice<E>> all(E[] values, Function<E, String> key) {
        return Arrays.stream(values).map(value -> new Choice<>(key.apply(value), value)).toList();
    }

    /** {@code value} under the key {@code key} gives it. */
    public static <E> Choice<E> of(E value, Function<E, String> key) {
        return new Choice<>(key.apply(value), value);
    }
}
