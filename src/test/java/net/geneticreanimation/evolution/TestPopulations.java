package net.geneticreanimation.evolution;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/** Small hand-made populations for the operator tests. */
final class TestPopulations {
    private TestPopulations() {
    }

    /** A genome whose every gene is {@code value}. */
    static Genome constant(double value, int length) {
        double[] genes = new double[length];
        Arrays.fill(genes, value);
        return new Genome(genes);
    }

    /** {@code size} individuals; individual i has fitness i and genes all equal to i / size. */
    static List<Individual> ranked(int size, int length) {
        List<Individual> population = new ArrayList<>();
        for (int i = 0; i < size; i++) {
            population.add(new Individual(constant((double) i / size, length), Score.of(i)));
        }
        return population;
    }
}
