package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.render.PopulationPainter;

/**
 * One generation's individuals as the population view lists them, fittest first: rank, index
 * in the generation's file, fitness, and, when the body evolves, the body its genome makes and
 * its size against the run's starting body. Worked out from the run's files alone (the genes
 * are read, nothing is simulated). Immutable.
 *
 * @param generation  the generation's number
 * @param ranks       its individuals fittest first
 * @param cells       a thumbnail per individual, in rank order
 * @param sizes       each one's body size against the start body's (1 when the body is fixed), in rank order
 * @param evolves     whether the run evolves bodies
 * @param fitness     each one's fitness in rank order, NaN for a failed one
 */
record PopulationRows(int generation, PopulationRanks ranks, List<PopulationPainter.Cell> cells, double[] sizes,
                      boolean evolves, double[] fitness) {
    PopulationRows {
        cells = List.copyOf(cells);
        sizes = sizes.clone();
        fitness = fitness.clone();
    }

    static PopulationRows of(Generation generation, Blueprint blueprint) {
        PopulationRanks ranks = PopulationRanks.of(generation);
        List<Individual> individuals = generation.individuals();
        List<PopulationPainter.Cell> cells = new ArrayList<>(individuals.size());
        double[] sizes = new double[individuals.size()];
        double[] fitness = new double[individuals.size()];
        double startArea = area(blueprint.body());
        for (int rank = 0; rank < individuals.size(); rank++) {
            Individual individual = individuals.get(ranks.at(rank));
            BodyDefinition body = blueprint.expressedIn(individual.genome().genes()).body();
            double f = individual.score().failed() ? Double.NaN : individual.fitness();
            cells.add(new PopulationPainter.Cell(body, rank, f));
            sizes[rank] = area(body) / startArea;
            fitness[rank] = f;
        }
        return new PopulationRows(generation.number(), ranks, cells, sizes, blueprint.evolvesBody(), fitness);
    }

    private static double area(BodyDefinition body) {
        double area = 0;
        for (BodyDefinition.Part part : body.parts()) {
            area += part.widthPx() * part.heightPx();
        }
        return area;
    }

    int size() {
        return cells.size();
    }

    /** The individual's index in its generation of the row ranked {@code rank}. */
    int indexAt(int rank) {
        return ranks.at(rank);
    }

    /** The fitness of every individual in rank order, NaN for a failed one. */
    @Override
    public double[] fitness() {
        return fitness.clone();
    }

    /** The body size of the row ranked {@code rank}, as the table writes it: "x1.08". */
    String size(int rank) {
        return String.format(Locale.ROOT, "x%.2f", sizes[rank]);
    }
}
