package net.geneticreanimation.render;

import java.util.Arrays;
import java.util.List;

/**
 * A map of elites over any number of descriptors seen over two of them: each cell of the two
 * shows the best elite among the archive's cells that share its two coordinates (the first in
 * the archive's order among equals). Immutable.
 *
 * @param grid  the fitness grid over the two descriptors
 * @param elite for each cell of the grid ({@code row * columns + column}), the position of its
 *              elite in the archive's list, or -1 when the cell is empty
 */
public record MapProjection(FitnessGrid grid, int[] elite) {
    public MapProjection {
        if (elite.length != grid.columns() * grid.rows()) {
            throw new IllegalArgumentException("an elite or -1 for each cell, was " + elite.length);
        }
        elite = elite.clone();
    }

    @Override
    public int[] elite() {
        return elite.clone();
    }

    /**
     * The archive seen over descriptors {@code x} and {@code y}.
     *
     * @param axes       each descriptor's axis, in the archive's order
     * @param cells      each descriptor's number of cells
     * @param eliteCells each elite's cell: a coordinate per descriptor
     * @param fitness    each elite's fitness, finite
     */
    public static MapProjection of(List<DescriptorAxis> axes, int[] cells, List<int[]> eliteCells, double[] fitness,
                                   int x, int y, String unit) {
        if (axes.size() != cells.length || axes.size() < 2) {
            throw new IllegalArgumentException("two or more descriptors, each with its cells: " + axes.size()
                    + " axes, " + cells.length + " cell counts");
        }
        if (x < 0 || y < 0 || x >= cells.length || y >= cells.length || x == y) {
            throw new IllegalArgumentException("two descriptors of " + cells.length + ", was " + x + " and " + y);
        }
        if (eliteCells.size() != fitness.length) {
            throw new IllegalArgumentException(eliteCells.size() + " elites, " + fitness.length + " fitness values");
        }
        int columns = cells[x];
        int[] best = new int[columns * cells[y]];
        Arrays.fill(best, -1);
        double[] values = new double[best.length];
        Arrays.fill(values, Double.NaN);
        for (int e = 0; e < fitness.length; e++) {
            int[] cell = eliteCells.get(e);
            if (cell.length != cells.length || cell[x] < 0 || cell[x] >= cells[x] || cell[y] < 0 || cell[y] >= cells[y]) {
                throw new IllegalArgumentException("elite " + e + "'s cell " + Arrays.toString(cell) + " is not on the map");
            }
            int k = cell[y] * columns + cell[x];
            if (best[k] < 0 || fitness[e] > values[k]) {
                best[k] = e;
                values[k] = fitness[e];
            }
        }
        return new MapProjection(new FitnessGrid(axes.get(x), columns, axes.get(y), cells[y], values, unit), best);
    }
}
