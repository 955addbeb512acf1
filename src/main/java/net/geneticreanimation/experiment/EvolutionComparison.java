package net.geneticreanimation.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.function.IntFunction;

/**
 * Runs here against the 2009 program's, generation by generation: the best fitness of a
 * generation over every run of each side (median and interquartile range), and the two-sided
 * Mann–Whitney U test and Vargha–Delaney A of ours against theirs. Immutable.
 *
 * @param rows one per compared generation, in the order asked for
 */
public record EvolutionComparison(List<Row> rows) {
    /**
     * One generation compared.
     *
     * @param generation the generation, counting from 0
     * @param ours       the best fitness of that generation of every run here, px
     * @param theirs     the same of every run of the 2009 program, px
     * @param p          Mann–Whitney U p-value, two-sided
     * @param a          the chance that a run here has the better best (Vargha–Delaney A)
     */
    public record Row(int generation, double[] ours, double[] theirs, double p, double a) {
        public Row {
            ours = ours.clone();
            theirs = theirs.clone();
        }

        public double[] ours() {
            return ours.clone();
        }

        public double[] theirs() {
            return theirs.clone();
        }
    }

    public EvolutionComparison {
        rows = List.copyOf(rows);
    }

    /** Compares the bests of each of {@code generations}, given each side's bests of a generation. */
    public static EvolutionComparison of(List<Integer> generations, IntFunction<double[]> ours,
                                         IntFunction<double[]> theirs) {
        List<Row> rows = new ArrayList<>();
        for (int g : generations) {
            double[] here = ours.apply(g);
            double[] there = theirs.apply(g);
            rows.add(new Row(g, here, there, Statistics.mannWhitneyP(here, there), Statistics.varghaDelaneyA(here, there)));
        }
        return new EvolutionComparison(rows);
    }

    /** "median (p25 to p75)" of {@code values}, rounded to whole pixels. */
    public static String medianAndQuartiles(double[] values) {
        return String.format(java.util.Locale.ROOT, "%.0f (%.0f to %.0f)", Statistics.median(values),
                Statistics.percentile(values, 25), Statistics.percentile(values, 75));
    }
}
