package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.render.FitnessGrid;
import net.geneticreanimation.render.MapPainter;

/**
 * A generation's map as the map view shows it, with no widget: the fitness grid over the two
 * descriptors chosen, and each cell's elite, to replay when the cell is clicked. Immutable.
 *
 * @param generation  the generation whose archive it is
 * @param descriptors the names of the run's descriptors, in the run's order
 * @param x           the descriptor along x, a position in {@code descriptors}
 * @param y           the descriptor along y
 * @param elites      a cell's elite ({@code row * columns + column}), null when the cell is empty
 * @param caption     what is written above the map: its generation, coverage and QD-score
 */
record MapShown(int generation, List<String> descriptors, int x, int y, FitnessGrid grid, List<Elite> elites,
                String caption) implements MapView.Shown {
    /** An elite: the generation it was evaluated in, its position in that generation's file, its genome. Immutable. */
    record Elite(int generation, int index, Genome genome, double fitness) {
        Elite {
            Objects.requireNonNull(genome, "genome");
            if (generation < 0 || index < 0) {
                throw new IllegalArgumentException("an elite is of a generation and a position >= 0, was "
                        + generation + ", " + index);
            }
        }
    }

    MapShown {
        descriptors = List.copyOf(descriptors);
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(caption, "caption");
        if (x < 0 || y < 0 || x >= descriptors.size() || y >= descriptors.size() || x == y) {
            throw new IllegalArgumentException("two descriptors of " + descriptors.size() + ", was " + x + " and " + y);
        }
        if (elites.size() != grid.columns() * grid.rows()) {
            throw new IllegalArgumentException("a cell's elite or null for each of " + grid.columns() * grid.rows()
                    + " cells, was " + elites.size());
        }
        for (int k = 0; k < elites.size(); k++) {
            if ((elites.get(k) == null) != Double.isNaN(grid.fitness()[k])) {
                throw new IllegalArgumentException("cell " + k + " is filled in the grid or the elites, not both");
            }
        }
        elites = Collections.unmodifiableList(new ArrayList<>(elites));
    }

    /** The elite of {@code cell}, if the cell holds one. */
    Optional<Elite> eliteAt(MapPainter.Cell cell) {
        if (cell.column() >= grid.columns() || cell.row() >= grid.rows()) {
            return Optional.empty();
        }
        return Optional.ofNullable(elites.get(cell.row() * grid.columns() + cell.column()));
    }

    /** The cell whose elite is individual {@code index} of generation {@code generation}, if one is. */
    Optional<MapPainter.Cell> cellOf(int generation, int index) {
        for (int k = 0; k < elites.size(); k++) {
            Elite elite = elites.get(k);
            if (elite != null && elite.generation() == generation && elite.index() == index) {
                return Optional.of(new MapPainter.Cell(k % grid.columns(), k / grid.columns()));
            }
        }
        return Optional.empty();
    }
}
