package net.geneticreanimation.base;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * Why values that are each in range do not go together (the elite larger than the population,
 * say): a rule between settings, kept once by the record that owns them, and the keys of the
 * settings it involves, the one to blame first first. The record refuses such values with it;
 * the settings word it at the edge, naming where the first involved setting the user gave came
 * from. Immutable.
 *
 * @param reason   the problem, worded as the settings word it, e.g. {@code elite must be in 0..4, was 5}
 * @param involved the keys of the settings it involves, at least one
 */
public record Refusal(String reason, List<String> involved) {
    public Refusal {
        Objects.requireNonNull(reason, "reason");
        involved = List.copyOf(involved);
        if (involved.isEmpty()) {
            throw new IllegalArgumentException("a refusal involves at least one setting");
        }
    }

    /** A refusal of these settings' values, by their declarations. */
    public static Refusal of(String reason, Keyed... involved) {
        return new Refusal(reason, java.util.Arrays.stream(involved).map(Keyed::key).toList());
    }

    /** Throws {@code refusal}'s reason as an {@link IllegalArgumentException}, if there is one: a record's own check. */
    public static void check(Optional<Refusal> refusal) {
        if (refusal.isPresent()) {
            throw new IllegalArgumentException(refusal.get().reason());
        }
    }
}
