package net.geneticreanimation.search;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.TreeMap;
import net.geneticreanimation.evolution.Algorithm;
import net.geneticreanimation.evolution.Behaviour;
import net.geneticreanimation.evolution.CrossoverKind;
import net.geneticreanimation.evolution.GaSettings;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.MutationKind;
import net.geneticreanimation.evolution.Offspring;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.evolution.SelectionKind;
import org.junit.jupiter.api.Test;

/** Novelty search's and MAP-Elites' breeders on hand-made generations, with archives kept in memory. */
class BehaviourBreedersTest {
    private static final BehaviourSpace SPACE = new BehaviourSpace(List.of("a", "b"), new double[] {0, 0},
            new double[] {1, 2}, 1, 0.5, 2, false, 100);

    /** Archives in memory, as a run folder keeps them. */
    static final class Memory implements Archives {
        final Map<Integer, String> texts = new TreeMap<>();

        @Override
        public void saveArchive(int generation, String text) {
            texts.put(generation, text);
        }

        @Override
        public Saved loadArchive(int generation) {
            if (!texts.containsKey(generation)) {
                throw new Unreadable(Path.of("archive-" + generation + ".txt"), 1, "is missing");
            }
            return new Saved(Path.of("archive-" + generation + ".txt"), texts.get(generation));
        }
    }

    private static GaSettings settings(int population, double mutationRate) {
        return new GaSettings(population, 0.7, mutationRate, 2, 1, SelectionKind.TOURNAMENT, CrossoverKind.ONE_POINT,
                MutationKind.GAUSSIAN, 0.1, Algorithm.GA, GaSettings.DEFAULT_CMA_SIGMA);
    }

    private static Individual life(double gene, double fitness, double... behaviour) {
        return new Individual(new Genome(new double[] {gene, gene / 2, -gene}), Score.of(fitness),
                new Behaviour(behaviour));
    }

    private static Individual failed(double gene) {
        return new Individual(new Genome(new double[] {gene, 0, 0}), Score.failure(), new Behaviour(new double[] {0, 0}));
    }

    @Test
    void noveltyIsTheMeanDistanceToTheNearestAndTheNovelEnterTheArchive() {
        Memory archives = new Memory();
        NoveltyBreeder breeder = new NoveltyBreeder(settings(4, 0.5), SPACE, archives);
        Generation first = new Generation(0, List.of(life(0.1, 5, 0, 0), life(0.2, 6, 0, 0), life(0.3, -2, 1, 0),
                failed(0.4)));
        breeder.evaluated(first);
        NoveltyArchive archive = breeder.archiveAfter(0);
        // k = 1, b scaled by its range 2: the two at (0, 0) are each other's nearest; (1, 0) is 1 from them.
        assertThat(archive.novelty()).containsExactly(0, 0, 1, 0);
        assertThat(archive.members()).hasSize(1);
        assertThat(archive.members().get(0).fitness()).isEqualTo(-2);
        assertThat(archive.members().get(0).values()).containsExactly(1, 0);

        Generation second = new Generation(1, List.of(life(0.5, 1, 1, 2), life(0.6, 1, 1, 0), life(0.7, 1, 0, 0),
                life(0.8, 1, 0.5, 1)));
        breeder.evaluated(second);
        // Against the archive's (1, 0) and each other (b scaled by 2): (1, 2), (0, 0) and (0.5, 1) are each
        // √(0.25 + 0.25) from the nearest; (1, 0) is the archive's.
        assertThat(breeder.archiveAfter(1).novelty()).containsExactly(Math.sqrt(0.5), 0, Math.sqrt(0.5),
                Math.sqrt(0.5));
        assertThat(breeder.archiveAfter(1).members()).extracting(m -> m.values()[1]).containsExactly(0.0, 2.0, 0.0, 1.0);
        assertThat(NoveltyArchive.parse(Path.of("x"), archives.texts.get(1)).text()).isEqualTo(archives.texts.get(1));
    }

    @Test
    void noveltyBreedsTheWholePopulationAndAResumedBreederBreedsTheSame() {
        Memory archives = new Memory();
        NoveltyBreeder breeder = new NoveltyBreeder(settings(4, 0.5), SPACE, archives);
        Generation first = new Generation(0, List.of(life(0.1, 5, 0, 0), life(0.2, 6, 0, 0), life(0.3, -2, 1, 0),
                failed(0.4)));
        breeder.evaluated(first);
        Offspring offspring = breeder.breed(first, new SplittableRandom(3));
        assertThat(offspring.elite()).isEmpty();
        assertThat(offspring.newcomers()).hasSize(4);
        Offspring resumed = new NoveltyBreeder(settings(4, 0.5), SPACE, archives).breed(first, new SplittableRandom(3));
        assertThat(resumed.newcomers()).isEqualTo(offspring.newcomers());
        assertThatThrownBy(() -> new NoveltyBreeder(settings(4, 0.5), SPACE, new Memory())
                .breed(first, new SplittableRandom(3))).isInstanceOf(Archives.Unreadable.class)
                .hasMessage("archive-0.txt:1: is missing");
    }

    @Test
    void mapElitesKeepsTheFittestPerCellAndBreedsOnlyFromElites() {
        Memory archives = new Memory();
        MapElitesBreeder breeder = new MapElitesBreeder(settings(6, 0), SPACE, archives);
        Generation first = new Generation(0, List.of(life(0.1, 5, 0.1, 0.1), life(0.2, 6, 0.2, 0.2),
                life(0.3, -2, 0.9, 1.9), failed(0.4), life(0.5, 1, 0.9, 0.1)));
        breeder.evaluated(first);
        EliteMap map = breeder.mapAfter(0);
        assertThat(map.cells()).isEqualTo(4);
        assertThat(map.elites()).extracting(EliteMap.Elite::fitness).containsExactly(6.0, 1.0, -2.0);
        assertThat(map.coverage()).isEqualTo(0.75);
        assertThat(map.qdScore()).isEqualTo(6 + 1 - 2 + 300);
        // No mutation: every child is an elite's genome.
        List<Genome> elites = map.elites().stream().map(EliteMap.Elite::genome).toList();
        Offspring offspring = breeder.breed(first, new SplittableRandom(5));
        assertThat(offspring.elite()).isEmpty();
        assertThat(offspring.newcomers()).hasSize(6).allSatisfy(child -> assertThat(elites).contains(child));
        assertThat(offspring.newcomers().stream().distinct().count()).as("drawn at random").isGreaterThan(1);
        Offspring resumed = new MapElitesBreeder(settings(6, 0), SPACE, archives).breed(first, new SplittableRandom(5));
        assertThat(resumed.newcomers()).isEqualTo(offspring.newcomers());
    }

    @Test
    void mapElitesWithCrossoverCrossesTwoElites() {
        Memory archives = new Memory();
        BehaviourSpace crossing = new BehaviourSpace(List.of("a", "b"), new double[] {0, 0}, new double[] {1, 2}, 1,
                0.5, 2, true, 100);
        MapElitesBreeder breeder = new MapElitesBreeder(settings(40, 0), crossing, archives);
        Generation first = new Generation(0, List.of(life(0.2, 6, 0.2, 0.2), life(0.8, 1, 0.9, 0.1)));
        breeder.evaluated(first);
        List<Genome> children = breeder.breed(first, new SplittableRandom(7)).newcomers();
        List<Genome> parents = List.of(first.individuals().get(0).genome(), first.individuals().get(1).genome());
        assertThat(children).anySatisfy(child -> assertThat(parents).doesNotContain(child));
    }
}
