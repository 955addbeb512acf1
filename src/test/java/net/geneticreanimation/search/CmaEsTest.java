package net.geneticreanimation.search;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.function.ToDoubleFunction;
import org.apache.commons.math3.optim.InitialGuess;
import org.apache.commons.math3.optim.MaxEval;
import org.apache.commons.math3.optim.SimpleBounds;
import org.apache.commons.math3.optim.nonlinear.scalar.GoalType;
import org.apache.commons.math3.optim.nonlinear.scalar.ObjectiveFunction;
import org.apache.commons.math3.optim.nonlinear.scalar.noderiv.CMAESOptimizer;
import org.apache.commons.math3.random.MersenneTwister;
import org.junit.jupiter.api.Test;

/**
 * {@link CmaEs} against Apache Commons Math's CMAESOptimizer (the same tutorial's algorithm; its
 * active covariance update off, as ours has none) on the sphere and Rosenbrock's function in
 * 10 dimensions: the median number of evaluations until the best value is below 1e-8, over 7
 * seeds each, must be within a factor of {@value #FACTOR} of the library's.
 */
class CmaEsTest {
    private static final int N = 10;
    private static final double TARGET = 1e-8;
    private static final double FACTOR = 1.5;
    private static final int SEEDS = 7;

    private static double sphere(double[] x) {
        double sum = 0;
        for (double v : x) {
            sum += v * v;
        }
        return sum;
    }

    private static double rosenbrock(double[] x) {
        double sum = 0;
        for (int i = 0; i + 1 < x.length; i++) {
            double a = x[i + 1] - x[i] * x[i];
            double b = 1 - x[i];
            sum += 100 * a * a + b * b;
        }
        return sum;
    }

    @Test
    void reachesTheSphereTargetInAboutAsManyEvaluationsAsTheLibrary() {
        assertWithinFactorOfTheLibrary(CmaEsTest::sphere, 1.0, 0.5);
    }

    @Test
    void reachesTheRosenbrockTargetInAboutAsManyEvaluationsAsTheLibrary() {
        assertWithinFactorOfTheLibrary(CmaEsTest::rosenbrock, 0.0, 0.5);
    }

    private static void assertWithinFactorOfTheLibrary(ToDoubleFunction<double[]> f, double start, double sigma) {
        double ours = median(seed -> ours(f, start, sigma, seed));
        double library = median(seed -> library(f, start, sigma, seed));
        assertThat(ours / library).as("evaluations to %s: ours %s, the library's %s", TARGET, ours, library)
                .isBetween(1 / FACTOR, FACTOR);
    }

    private static double median(java.util.function.IntToDoubleFunction evaluations) {
        double[] counts = new double[SEEDS];
        for (int seed = 0; seed < SEEDS; seed++) {
            counts[seed] = evaluations.applyAsDouble(seed + 1);
        }
        Arrays.sort(counts);
        return counts[SEEDS / 2];
    }

    private static double ours(ToDoubleFunction<double[]> f, double start, double sigma, long seed) {
        CmaEs cma = new CmaEs(N, CmaEs.defaultLambda(N));
        double[] mean = new double[N];
        Arrays.fill(mean, start);
        CmaState state = cma.initial(mean, sigma);
        SplittableRandom random = new SplittableRandom(seed);
        int evaluations = 0;
        while (evaluations < 100_000) {
            double[][] points = cma.ask(state, random);
            double[] fitness = new double[points.length];
            for (int k = 0; k < points.length; k++) {
                double value = f.applyAsDouble(points[k]);
                evaluations++;
                if (value < TARGET) {
                    return evaluations;
                }
                fitness[k] = -value;
            }
            state = cma.tell(state, points, fitness);
        }
        throw new AssertionError("did not reach " + TARGET);
    }

    private static double library(ToDoubleFunction<double[]> f, double start, double sigma, long seed) {
        int[] evaluations = {0};
        int[] reached = {-1};
        CMAESOptimizer optimizer = new CMAESOptimizer(100_000, TARGET, false, 0, 0, new MersenneTwister(seed), false,
                null);
        double[] guess = new double[N];
        Arrays.fill(guess, start);
        double[] sigmas = new double[N];
        Arrays.fill(sigmas, sigma);
        optimizer.optimize(new MaxEval(100_000), new ObjectiveFunction(x -> {
            evaluations[0]++;
            double value = f.applyAsDouble(x);
            if (value < TARGET && reached[0] < 0) {
                reached[0] = evaluations[0];
            }
            return value;
        }), GoalType.MINIMIZE, new InitialGuess(guess), SimpleBounds.unbounded(N),
                new CMAESOptimizer.Sigma(sigmas), new CMAESOptimizer.PopulationSize(CmaEs.defaultLambda(N)));
        assertThat(reached[0]).as("the library reached the target").isPositive();
        return reached[0];
    }

    @Test
    void theSameStateAndSeedGiveTheSameBitsAndTheStateReadsBackExactly() {
        CmaEs cma = new CmaEs(5, 8);
        CmaState state = cma.initial(new double[] {0.1, -0.2, 0.3, 0, 0.5}, 0.3);
        for (int g = 0; g < 20; g++) {
            double[][] points = cma.ask(state, new SplittableRandom(g));
            assertThat(cma.ask(state, new SplittableRandom(g))).isDeepEqualTo(points);
            double[] fitness = Arrays.stream(points).mapToDouble(p -> -rosenbrock(p)).toArray();
            state = cma.tell(state, points, fitness);
            assertThat(CmaState.parse(state.text())).isEqualTo(state);
        }
        assertThat(state.generation()).isEqualTo(20);
    }

    @Test
    void theTutorialsDefaultsAndBadSizesAreRefused() {
        assertThat(CmaEs.defaultLambda(10)).isEqualTo(10);
        assertThat(CmaEs.defaultLambda(25)).isEqualTo(13);
        assertThatThrownBy(() -> new CmaEs(0, 10)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new CmaEs(3, 1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new CmaEs(2, 4).initial(new double[] {0, 0}, 0))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
