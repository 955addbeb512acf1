package net.geneticreanimation.search;

import net.geneticreanimation.evolution.Breeder;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.GeneticAlgorithm;

/** The breeder of each {@link net.geneticreanimation.evolution.Algorithm}: the one place that maps a name to a search. */
public final class Breeders {
    private Breeders() {
    }

    /** The breeder {@code settings} name, for genomes of {@code genomeLength} genes; {@code states} keeps a stateful one's state. */
    public static Breeder of(GaSettings settings, int genomeLength, CmaEsBreeder.States states) {
        if (settings.algorithm().byBehaviour()) {
            throw new IllegalArgumentException(settings.algorithm().key() + " breeds by behaviour: give its space and archives");
        }
        return of(settings, genomeLength, states, null, null);
    }

    /**
     * As {@link #of(GaSettings, int, CmaEsBreeder.States)}; a search by behaviour (novelty,
     * map-elites) in {@code space}, keeping its archive in {@code archives}.
     */
    public static Breeder of(GaSettings settings, int genomeLength, CmaEsBreeder.States states, BehaviourSpace space,
                             Archives archives) {
        return switch (settings.algorithm()) {
            case GA -> new GeneticAlgorithm(settings);
            case CMA_ES -> new CmaEsBreeder(genomeLength, settings.populationSize(), settings.cmaSigma(), states);
            case NOVELTY -> new NoveltyBreeder(settings, space, archives);
            case MAP_ELITES -> new MapElitesBreeder(settings, space, archives);
        };
    }
}
