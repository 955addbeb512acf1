package net.geneticreanimation.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.evolution.Breeder;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.GeneticAlgorithm;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Offspring;
import net.geneticreanimation.evolution.Score;

/**
 * Novelty search (Lehman and Stanley 2011) as a {@link Breeder}: a life's novelty is the mean
 * distance of its descriptors (each scaled by its range) to its k nearest among the archive
 * before its generation and the rest of its generation (fewer if there are fewer; 0 if none);
 * the lives of a generation whose novelty is above the threshold then enter the archive, in
 * population order. The next generation is bred by the GA's selection, crossover and mutation
 * with novelty in place of fitness, and no elite. A life that failed has no novelty: it is
 * selected as a failed one and never enters the archive. Its fitness stays in the population
 * file and the statistics.
 *
 * <p>The archive after generation g, with that generation's novelty, is handed to {@link
 * Archives#saveArchive} as it is made and read back from {@link Archives#loadArchive} by a breeder that did
 * not make it (a resumed run). Not thread-safe.
 */
public final class NoveltyBreeder implements Breeder {
    private final GeneticAlgorithm ga;
    private final BehaviourSpace space;
    private final Archives archives;
    private int knownGeneration = -1;
    private NoveltyArchive known;

    public NoveltyBreeder(GaSettings settings, BehaviourSpace space, Archives archives) {
        this.ga = new GeneticAlgorithm(new GaSettings(settings.populationSize(), settings.crossoverRate(),
                settings.mutationRate(), settings.tournamentSize(), 0, settings.selection(), settings.crossover(),
                settings.mutation(), settings.mutationSigma()));
        this.space = space;
        this.archives = archives;
    }

    @Override
    public List<Genome> initialPopulation(int genomeLength, SplittableRandom random) {
        return ga.initialPopulation(genomeLength, random);
    }

    @Override
    public void evaluated(Generation generation) {
        List<NoveltyArchive.Member> members = new ArrayList<>(generation.number() == 0 ? List.of()
                : archiveAfter(generation.number() - 1).members());
        List<Individual> individuals = generation.individuals();
        List<double[]> others = new ArrayList<>(members.size() + individuals.size());
        members.forEach(member -> others.add(member.values()));
        int firstOfGeneration = others.size();
        for (Individual individual : individuals) {
            others.add(individual.score().failed() ? null : individual.behaviour().values());
        }
        double[] novelty = new double[individuals.size()];
        double[] distances = new double[others.size()];
        for (int i = 0; i < individuals.size(); i++) {
            double[] own = others.get(firstOfGeneration + i);
            if (own == null) {
                continue;
            }
            int n = 0;
            for (int j = 0; j < others.size(); j++) {
                if (j != firstOfGeneration + i && others.get(j) != null) {
                    distances[n++] = space.distance(own, others.get(j));
                }
            }
            Arrays.sort(distances, 0, n);
            int k = Math.min(space.noveltyK(), n);
            double sum = 0;
            for (int j = 0; j < k; j++) {
                sum += distances[j];
            }
            novelty[i] = k == 0 ? 0 : sum / k;
        }
        for (int i = 0; i < individuals.size(); i++) {
            Individual individual = individuals.get(i);
            if (!individual.score().failed() && novelty[i] > space.noveltyThreshold()) {
                members.add(new NoveltyArchive.Member(individual.fitness(), individual.behaviour().values(),
                        individual.genome()));
            }
        }
        NoveltyArchive archive = new NoveltyArchive(space.keys(), members, novelty);
        archives.saveArchive(generation.number(), archive.text());
        knownGeneration = generation.number();
        known = archive;
    }

    @Override
    public Offspring breed(Generation previous, SplittableRandom random) {
        double[] novelty = archiveAfter(previous.number()).novelty();
        List<Individual> individuals = previous.individuals();
        if (novelty.length != individuals.size()) {
            throw new IllegalStateException("the archive after generation " + previous.number() + " holds the novelty of "
                    + novelty.length + " individuals, the generation has " + individuals.size());
        }
        List<Individual> byNovelty = new ArrayList<>(individuals.size());
        for (int i = 0; i < individuals.size(); i++) {
            Individual individual = individuals.get(i);
            byNovelty.add(new Individual(individual.genome(), individual.score().failed() ? Score.failure()
                    : Score.of(novelty[i])));
        }
        return new Offspring(List.of(), ga.breed(new Generation(previous.number(), byNovelty), random).newcomers());
    }

    /** The archive after generation {@code generation}: the one this breeder made last, or the one kept. */
    public NoveltyArchive archiveAfter(int generation) {
        if (generation == knownGeneration) {
            return known;
        }
        Archives.Saved saved = archives.loadArchive(generation);
        NoveltyArchive archive = NoveltyArchive.parse(saved.file(), saved.text());
        if (!archive.descriptors().equals(space.keys())) {
            throw new Archives.Unreadable(saved.file(), 3, "the archive is over " + archive.descriptors()
                    + ", the run's descriptors are " + space.keys());
        }
        knownGeneration = generation;
        known = archive;
        return archive;
    }
}
