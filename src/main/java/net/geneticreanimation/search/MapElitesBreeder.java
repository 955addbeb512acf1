package net.geneticreanimation.search;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.evolution.Breeder;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Offspring;

/**
 * MAP-Elites (Mouret and Clune 2015) as a {@link Breeder}: each evaluated generation is offered
 * to the {@link EliteMap} in population order (a life that failed is not: its descriptors say
 * nothing), and each child of the next is a uniformly drawn elite (with {@code mapCrossover},
 * crossed with a second one by the crossover setting) mutated by the mutation settings. A first
 * generation is random, as the GA's; an empty map (every life failed) breeds random genomes. No
 * elite is copied: every genome of a generation is evaluated.
 *
 * <p>The map after generation g is handed to {@link Archives#saveArchive} as it is made and read back
 * from {@link Archives#loadArchive} by a breeder that did not make it (a resumed run). Not thread-safe.
 */
public final class MapElitesBreeder implements Breeder {
    private final GaSettings settings;
    private final BehaviourSpace space;
    private final Archives archives;
    private int knownGeneration = -1;
    private EliteMap known;

    public MapElitesBreeder(GaSettings settings, BehaviourSpace space, Archives archives) {
        this.settings = settings;
        this.space = space;
        this.archives = archives;
    }

    @Override
    public List<Genome> initialPopulation(int genomeLength, SplittableRandom random) {
        return Genome.randomPopulation(settings.populationSize(), genomeLength, random);
    }

    @Override
    public void evaluated(Generation generation) {
        EliteMap map = generation.number() == 0 ? space.emptyMap() : mapAfter(generation.number() - 1);
        for (Individual individual : generation.individuals()) {
            if (!individual.score().failed()) {
                map = map.with(individual.fitness(), individual.behaviour().values(), individual.genome());
            }
        }
        archives.saveArchive(generation.number(), map.text());
        knownGeneration = generation.number();
        known = map;
    }

    @Override
    public Offspring breed(Generation previous, SplittableRandom random) {
        List<EliteMap.Elite> elites = mapAfter(previous.number()).elites();
        int genomeLength = previous.individuals().get(0).genome().length();
        List<Genome> children = new ArrayList<>(settings.populationSize());
        for (int i = 0; i < settings.populationSize(); i++) {
            SplittableRandom own = random.split();
            if (elites.isEmpty()) {
                children.add(Genome.random(genomeLength, own));
                continue;
            }
            Genome child = elites.get(own.nextInt(elites.size())).genome();
            if (space.mapCrossover()) {
                child = settings.crossover().cross(child, elites.get(own.nextInt(elites.size())).genome(), own);
            }
            children.add(settings.mutation().mutate(child, settings.mutationRate(), settings.mutationSigma(), own));
        }
        return new Offspring(List.of(), children);
    }

    /** The map after generation {@code generation}: the one this breeder made last, or the one kept. */
    public EliteMap mapAfter(int generation) {
        if (generation == knownGeneration) {
            return known;
        }
        Archives.Saved saved = archives.loadArchive(generation);
        EliteMap map = EliteMap.parse(saved.file(), saved.text());
        if (!map.descriptors().equals(space.keys())) {
            throw new Archives.Unreadable(saved.file(), 3, "the map is over " + map.descriptors()
                    + ", the run's descriptors are " + space.keys());
        }
        knownGeneration = generation;
        known = map;
        return map;
    }
}
