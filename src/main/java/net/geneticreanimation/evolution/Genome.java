package net.geneticreanimation.evolution;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.random.RandomGenerator;

/**
 * A genotype: the brain's weights, each a finite number in [-1, 1].
 *
 * <p>Immutable and thread-safe: the array is copied in and out.
 */
public final class Genome {
    /** Smallest and largest allowed gene, the range of the original's random weights. */
    public static final double MIN_GENE = -1.0;
    public static final double MAX_GENE = 1.0;

    private final double[] genes;

    /**
     * @param genes the weights; copied
     * @throws IllegalArgumentException if empty, or a gene is not finite or outside [-1, 1]
     */
    public Genome(double[] genes) {
        if (genes.length == 0) {
            throw new IllegalArgumentException("a genome needs at least one gene");
        }
        for (int i = 0; i < genes.length; i++) {
            String problem = geneProblem(genes[i]);
            if (problem != null) {
                throw new IllegalArgumentException("gene " + i + " " + problem);
            }
        }
        this.genes = genes.clone();
    }

    /** Why {@code gene} is not allowed, or null if it is: the one place that rule lives. */
    public static String geneProblem(double gene) {
        if (!Double.isFinite(gene)) {
            return "is not finite: " + gene;
        }
        if (gene < MIN_GENE || gene > MAX_GENE) {
            return "is outside [-1, 1]: " + gene;
        }
        return null;
    }

    /** A random genome of {@code length} genes, each uniform in [-1, 1), as the original's initial population. */
    public static Genome random(int length, RandomGenerator random) {
        double[] genes = new double[length];
        for (int i = 0; i < length; i++) {
            genes[i] = randomGene(random);
        }
        return new Genome(genes);
    }

    /** {@code count} random genomes of {@code length} genes, a first population: one split generator per genome. */
    public static List<Genome> randomPopulation(int count, int length, SplittableRandom random) {
        List<Genome> genomes = new ArrayList<>(count);
        for (int i = 0; i < count; i++) {
            genomes.add(random(length, random.split()));
        }
        return genomes;
    }

    /** One uniform gene, used for initial genomes and for mutation. */
    static double randomGene(RandomGenerator random) {
        return random.nextDouble(MIN_GENE, MAX_GENE);
    }

    public int length() {
        return genes.length;
    }

    public double gene(int i) {
        return genes[i];
    }

    /** A copy of the genes. */
    public double[] genes() {
        return genes.clone();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Genome other && Arrays.equals(genes, other.genes);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(genes);
    }

    @Override
    public String toString() {
        return "Genome" + Arrays.toString(genes);
    }
}
