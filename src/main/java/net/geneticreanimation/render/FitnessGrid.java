package net.geneticreanimation.render;

import java.util.Objects;

/**
 * A map's fitness over two descriptors: {@code columns} cells along {@code x}, {@code rows}
 * along {@code y} (row 0 at y's low end), each the fitness of its elite or NaN when the cell is
 * empty. Immutable: the array is copied in and out.
 *
 * @param fitness row by row: cell (column, row) is {@code fitness[row * columns + column]}
 * @param unit    the fitness's unit, e.g. "px"
 */
public record FitnessGrid(DescriptorAxis x, int columns, DescriptorAxis y, int rows, double[] fitness, String unit) {
    public FitnessGrid {
        Objects.requireNonNull(x, "x");
        Objects.requireNonNull(y, "y");
        Objects.requireNonNull(unit, "unit");
        if (columns < 1 || rows < 1) {
            throw new IllegalArgumentException("a map has a cell at least, was " + columns + " x " + rows);
        }
        if (fitness.length != columns * rows) {
            throw new IllegalArgumentException(columns + " x " + rows + " cells need as many values, were "
                    + fitness.length);
        }
        for (double value : fitness) {
            if (Double.isInfinite(value)) {
                throw new IllegalArgumentException("a cell's fitness is finite or NaN (empty), was " + value);
            }
        }
        fitness = fitness.clone();
    }

    @Override
    public double[] fitness() {
        return fitness.clone();
    }

    /** The fitness in cell ({@code column}, {@code row}), NaN if it is empty. */
    public double at(int column, int row) {
        if (column < 0 || column >= columns || row < 0 || row >= rows) {
            throw new IndexOutOfBoundsException("no cell (" + column + ", " + row + ") in " + columns + " x " + rows);
        }
        return fitness[row * columns + column];
    }

    /** How many cells hold an elite. */
    public int filled() {
        int filled = 0;
        for (double value : fitness) {
            if (!Double.isNaN(value)) {
                filled++;
            }
        }
        return filled;
    }

    /** The best fitness of a cell, NaN if every cell is empty. */
    public double best() {
        double best = Double.NaN;
        for (double value : fitness) {
            if (!Double.isNaN(value) && !(value <= best)) {
                best = value;
            }
        }
        return best;
    }

    /** The worst fitness of a filled cell, NaN if every cell is empty. */
    public double worst() {
        double worst = Double.NaN;
        for (double value : fitness) {
            if (!Double.isNaN(value) && !(value >= worst)) {
                worst = value;
            }
        }
        return worst;
    }
}
