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
        return switch (settings.algorithm()) {
            case GA -> new GeneticAlgorithm(settings);
            case CMA_ES -> new CmaEsBreeder(genomeLength, settings.populationSize(), settings.cmaSigma(), states);
        };
    }
}
