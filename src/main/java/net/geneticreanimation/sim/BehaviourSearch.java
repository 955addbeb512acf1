package net.geneticreanimation.sim;

import java.util.List;
import java.util.Optional;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.base.Refusal;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.evolution.Algorithm;

/**
 * The settings of the searches that breed by behaviour (algorithm novelty and map-elites): the
 * behaviour descriptors and each search's parameters, each setting declared here once
 * ({@link Parameter}) and checked through it, and the rules with the algorithm and the body kept
 * in {@link #problem}. Immutable; validated.
 *
 * @param descriptors       what a life's behaviour is, in order (at least one)
 * @param noveltyK          novelty search's neighbours: a behaviour's novelty is its mean distance to the k nearest
 * @param noveltyThreshold  the novelty above which a behaviour enters the novelty archive, in range-scaled units
 * @param mapResolution     MAP-Elites' cells per descriptor
 * @param mapCrossover      whether MAP-Elites crosses two elites before mutating (else it mutates one)
 */
public record BehaviourSearch(List<Descriptor> descriptors, int noveltyK, double noveltyThreshold, int mapResolution,
                              boolean mapCrossover) {
    public static final int DEFAULT_NOVELTY_K = 15;
    public static final double DEFAULT_NOVELTY_THRESHOLD = 0.05;
    public static final int DEFAULT_MAP_RESOLUTION = 10;
    public static final int MAX_NOVELTY_K = 10_000;
    public static final int MAX_MAP_RESOLUTION = 1000;
    /** The largest novelty threshold: above the largest distance of behaviours in range, √13. */
    public static final double MAX_NOVELTY_THRESHOLD = 10;
    /** The most cells a MAP-Elites grid may have. */
    public static final int MAX_MAP_CELLS = 1_000_000;

    public static final Parameter DESCRIPTORS = Parameter.typed("descriptors", "airborne,turns", "LIST",
            "The behaviour descriptors novelty search and MAP-Elites breed by, after the start: "
            + Keyed.described(Descriptor.ALL.subList(0, 6), d -> d.help() + ", " + d.unit() + " in [" + d.low() + ", "
            + d.high() + "]", ", ") + " .. duty-" + Descriptor.MAX_FOOT + ". See docs/search.md.");
    public static final Parameter NOVELTY_K = Parameter.whole("novelty-k", 1, MAX_NOVELTY_K,
            Integer.toString(DEFAULT_NOVELTY_K), "K", "Novelty search's neighbours (algorithm=novelty): a life's"
            + " novelty is the mean distance of its descriptors, each scaled by its range, to the k nearest in the"
            + " archive and its generation.");
    public static final Parameter NOVELTY_THRESHOLD = Parameter.decimal("novelty-threshold", 0, MAX_NOVELTY_THRESHOLD,
            Double.toString(DEFAULT_NOVELTY_THRESHOLD), "NOVELTY",
            "The novelty above which a life enters the novelty archive (algorithm=novelty), in range-scaled units.");
    public static final Parameter MAP_RESOLUTION = Parameter.whole("map-resolution", 1, MAX_MAP_RESOLUTION,
            Integer.toString(DEFAULT_MAP_RESOLUTION), "CELLS",
            "MAP-Elites' cells per descriptor (algorithm=map-elites), each descriptor's range cut into equal cells.");
    public static final Parameter MAP_CROSSOVER = Parameter.typed("map-crossover", "false", "BOOLEAN",
            "Whether MAP-Elites crosses two random elites (with the crossover setting) before mutating the child"
            + " (algorithm=map-elites); else it mutates one.");

    /** The default descriptors, as their setting's declaration names them: what every body has. */
    public static final List<Descriptor> DEFAULT_DESCRIPTORS = java.util.Arrays.stream(
            DESCRIPTORS.defaultText().split(",")).map(key -> Descriptor.ofKey(key).orElseThrow()).toList();
    /** The defaults, as the declarations above give them. */
    public static final BehaviourSearch DEFAULT = new BehaviourSearch(DEFAULT_DESCRIPTORS, NOVELTY_K.defaultWhole(),
            NOVELTY_THRESHOLD.defaultDecimal(), MAP_RESOLUTION.defaultWhole(),
            Boolean.parseBoolean(MAP_CROSSOVER.defaultText()));

    public BehaviourSearch {
        descriptors = List.copyOf(descriptors);
        if (descriptors.isEmpty() || descriptors.stream().distinct().count() != descriptors.size()) {
            throw new IllegalArgumentException("descriptors must name at least one descriptor, each once");
        }
        NOVELTY_K.check(noveltyK);
        NOVELTY_THRESHOLD.check(noveltyThreshold);
        MAP_RESOLUTION.check(mapResolution);
    }

    /**
     * The rules of these settings with the run's algorithm and starting body, kept here once: a
     * search by behaviour reads only descriptors the body has (a foot's duty factor), and
     * MAP-Elites needs two or more descriptors on a grid of at most {@link #MAX_MAP_CELLS} cells.
     * The first broken, or none.
     */
    public Optional<Refusal> problem(Algorithm algorithm, BodyDefinition start) {
        if (algorithm.byBehaviour()) {
            for (Descriptor descriptor : descriptors) {
                String problem = descriptor.problemFor(start);
                if (problem != null) {
                    return Optional.of(Refusal.of(problem, DESCRIPTORS));
                }
            }
        }
        if (algorithm == Algorithm.MAP_ELITES) {
            if (descriptors.size() < 2) {
                return Optional.of(Refusal.of("algorithm=map-elites needs a grid over two or more descriptors; "
                        + DESCRIPTORS.key() + " names " + descriptors.size(), DESCRIPTORS));
            }
            if (Math.pow(mapResolution, descriptors.size()) > MAX_MAP_CELLS) {
                return Optional.of(Refusal.of(MAP_RESOLUTION.key() + " " + mapResolution + " over "
                        + descriptors.size() + " descriptors is a grid of more than " + MAX_MAP_CELLS + " cells",
                        MAP_RESOLUTION, DESCRIPTORS));
            }
        }
        return Optional.empty();
    }

    /** A builder that starts from the defaults ({@link #DEFAULT}): set only what differs. */
    public static Builder builder() {
        return new Builder(DEFAULT);
    }

    /** A builder that starts from these settings. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** Behaviour search settings by name, the others as they started. Not thread-safe. */
    public static final class Builder {
        private List<Descriptor> descriptors;
        private int noveltyK;
        private double noveltyThreshold;
        private int mapResolution;
        private boolean mapCrossover;

        private Builder(BehaviourSearch from) {
            descriptors = from.descriptors;
            noveltyK = from.noveltyK;
            noveltyThreshold = from.noveltyThreshold;
            mapResolution = from.mapResolution;
            mapCrossover = from.mapCrossover;
        }

        public Builder descriptors(List<Descriptor> value) {
            descriptors = value;
            return this;
        }

        public Builder noveltyK(int value) {
            noveltyK = value;
            return this;
        }

        public Builder noveltyThreshold(double value) {
            noveltyThreshold = value;
            return this;
        }

        public Builder mapResolution(int value) {
            mapResolution = value;
            return this;
        }

        public Builder mapCrossover(boolean value) {
            mapCrossover = value;
            return this;
        }

        /** The settings, checked. */
        public BehaviourSearch build() {
            return new BehaviourSearch(descriptors, noveltyK, noveltyThreshold, mapResolution, mapCrossover);
        }
    }

    /** The descriptors' keys, in order. */
    public List<String> keys() {
        return descriptors.stream().map(Descriptor::key).toList();
    }

    /** Each descriptor's range's low end, in order. */
    public double[] low() {
        return descriptors.stream().mapToDouble(Descriptor::low).toArray();
    }

    /** Each descriptor's range's high end, in order. */
    public double[] high() {
        return descriptors.stream().mapToDouble(Descriptor::high).toArray();
    }
}
