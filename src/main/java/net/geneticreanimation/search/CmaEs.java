package net.geneticreanimation.search;

import java.util.Arrays;
import java.util.Comparator;
import java.util.SplittableRandom;
import java.util.stream.IntStream;
import org.hipparchus.linear.Array2DRowRealMatrix;
import org.hipparchus.linear.EigenDecompositionSymmetric;
import org.hipparchus.linear.RealMatrix;

/**
 * The covariance matrix adaptation evolution strategy as ask and tell, after Hansen's tutorial
 * ("The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, with positive recombination
 * weights only and c_m = 1): {@link #ask} draws λ points from the state's distribution,
 * {@link #tell} updates the state from their fitness (higher is better). The strategy parameters
 * are the tutorial's defaults for n dimensions, λ and μ = ⌊λ / 2⌋:
 * <ul>
 * <li>w_i ∝ ln((λ + 1) / 2) − ln i, i = 1..μ, summing to 1; μ_eff = 1 / Σ w_i²;</li>
 * <li>c_σ = (μ_eff + 2) / (n + μ_eff + 5), d_σ = 1 + 2 max(0, √((μ_eff − 1) / (n + 1)) − 1) + c_σ;</li>
 * <li>c_c = (4 + μ_eff / n) / (n + 4 + 2 μ_eff / n);</li>
 * <li>c_1 = 2 / ((n + 1.3)² + μ_eff), c_μ = min(1 − c_1, 2 (μ_eff − 2 + 1 / μ_eff) / ((n + 2)² + μ_eff)).</li>
 * </ul>
 * Unbounded: a caller with bounds repairs the points it evaluates and tells those (see
 * {@link CmaEsBreeder}). The eigendecomposition of C (Hipparchus) is taken anew in each call,
 * from the state alone, so the same state and generator give the same bits. Immutable and
 * thread-safe.
 */
public final class CmaEs {
    private final int n;
    private final int lambda;
    private final int mu;
    private final double[] weights;
    private final double muEff;
    private final double cSigma;
    private final double dSigma;
    private final double cC;
    private final double c1;
    private final double cMu;
    private final double chiN;

    /**
     * @param n      dimensions, at least 1
     * @param lambda points per generation, at least 2
     */
    public CmaEs(int n, int lambda) {
        if (n < 1) {
            throw new IllegalArgumentException("CMA-ES needs at least 1 dimension, was " + n);
        }
        if (lambda < 2) {
            throw new IllegalArgumentException("CMA-ES needs at least 2 points per generation, was " + lambda);
        }
        this.n = n;
        this.lambda = lambda;
        this.mu = lambda / 2;
        double[] w = new double[mu];
        double sum = 0;
        for (int i = 0; i < mu; i++) {
            w[i] = Math.log((lambda + 1) / 2.0) - Math.log(i + 1);
            sum += w[i];
        }
        double squares = 0;
        for (int i = 0; i < mu; i++) {
            w[i] /= sum;
            squares += w[i] * w[i];
        }
        this.weights = w;
        this.muEff = 1 / squares;
        this.cSigma = (muEff + 2) / (n + muEff + 5);
        this.dSigma = 1 + 2 * Math.max(0, Math.sqrt((muEff - 1) / (n + 1)) - 1) + cSigma;
        this.cC = (4 + muEff / n) / (n + 4 + 2 * muEff / n);
        this.c1 = 2 / ((n + 1.3) * (n + 1.3) + muEff);
        this.cMu = Math.min(1 - c1, 2 * (muEff - 2 + 1 / muEff) / ((n + 2) * (n + 2) + muEff));
        this.chiN = Math.sqrt(n) * (1 - 1.0 / (4 * n) + 1.0 / (21.0 * n * n));
    }

    /** The tutorial's default population size for n dimensions: 4 + ⌊3 ln n⌋. */
    public static int defaultLambda(int n) {
        return 4 + (int) Math.floor(3 * Math.log(n));
    }

    public int lambda() {
        return lambda;
    }

    public int dimensions() {
        return n;
    }

    /** The first state: mean {@code mean}, step size {@code sigma}, C = I, both paths 0. */
    public CmaState initial(double[] mean, double sigma) {
        if (mean.length != n) {
            throw new IllegalArgumentException("mean of " + mean.length + " values for " + n + " dimensions");
        }
        double[][] c = new double[n][n];
        for (int i = 0; i < n; i++) {
            c[i][i] = 1;
        }
        return new CmaState(0, mean, sigma, c, new double[n], new double[n]);
    }

    /**
     * λ points m + σ B D z, z standard normal ({@link SplittableRandom#nextGaussian()}, point by
     * point, coordinate by coordinate).
     */
    public double[][] ask(CmaState state, SplittableRandom random) {
        requireFits(state);
        Eigen eigen = Eigen.of(state.covariance());
        double[] mean = state.mean();
        double[][] points = new double[lambda][n];
        double[] z = new double[n];
        for (int k = 0; k < lambda; k++) {
            for (int i = 0; i < n; i++) {
                z[i] = random.nextGaussian() * eigen.sqrtValues[i];
            }
            for (int i = 0; i < n; i++) {
                double y = 0;
                for (int j = 0; j < n; j++) {
                    y += eigen.vectors[i][j] * z[j];
                }
                points[k][i] = mean[i] + state.sigma() * y;
            }
        }
        return points;
    }

    /**
     * The state after {@code points} (drawn from {@code state}, or repaired from such) scored
     * {@code fitness}, higher better; ties keep the points' order.
     */
    public CmaState tell(CmaState state, double[][] points, double[] fitness) {
        requireFits(state);
        if (points.length != lambda || fitness.length != lambda) {
            throw new IllegalArgumentException("tell needs " + lambda + " points and fitnesses, was " + points.length
                    + " and " + fitness.length);
        }
        int[] best = IntStream.range(0, lambda).boxed()
                .sorted(Comparator.<Integer>comparingDouble(k -> fitness[k]).reversed()
                        .thenComparing(Comparator.naturalOrder()))
                .mapToInt(Integer::intValue).toArray();
        double sigma = state.sigma();
        double[] mean = state.mean();
        double[][] y = new double[mu][n];
        double[] yw = new double[n];
        for (int r = 0; r < mu; r++) {
            for (int i = 0; i < n; i++) {
                y[r][i] = (points[best[r]][i] - mean[i]) / sigma;
                yw[i] += weights[r] * y[r][i];
            }
        }
        double[] newMean = new double[n];
        for (int i = 0; i < n; i++) {
            newMean[i] = mean[i] + sigma * yw[i];
        }
        // C^(-1/2) y_w = B D^-1 B^T y_w
        Eigen eigen = Eigen.of(state.covariance());
        double[] bt = new double[n];
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int i = 0; i < n; i++) {
                s += eigen.vectors[i][j] * yw[i];
            }
            bt[j] = s / eigen.sqrtValues[j];
        }
        double[] ps = state.sigmaPath();
        double pathScale = Math.sqrt(cSigma * (2 - cSigma) * muEff);
        double psNorm = 0;
        for (int i = 0; i < n; i++) {
            double s = 0;
            for (int j = 0; j < n; j++) {
                s += eigen.vectors[i][j] * bt[j];
            }
            ps[i] = (1 - cSigma) * ps[i] + pathScale * s;
            psNorm += ps[i] * ps[i];
        }
        psNorm = Math.sqrt(psNorm);
        int generation = state.generation() + 1;
        double hSigma = psNorm / Math.sqrt(1 - Math.pow(1 - cSigma, 2.0 * generation)) < (1.4 + 2.0 / (n + 1)) * chiN
                ? 1 : 0;
        double[] pc = state.covariancePath();
        double cPathScale = hSigma * Math.sqrt(cC * (2 - cC) * muEff);
        for (int i = 0; i < n; i++) {
            pc[i] = (1 - cC) * pc[i] + cPathScale * yw[i];
        }
        double[][] c = state.covariance();
        double keep = 1 - c1 - cMu + (1 - hSigma) * c1 * cC * (2 - cC);
        for (int i = 0; i < n; i++) {
            for (int j = 0; j <= i; j++) {
                double rankMu = 0;
                for (int r = 0; r < mu; r++) {
                    rankMu += weights[r] * y[r][i] * y[r][j];
                }
                double value = keep * c[i][j] + c1 * pc[i] * pc[j] + cMu * rankMu;
                c[i][j] = value;
                c[j][i] = value;
            }
        }
        double newSigma = sigma * Math.exp((cSigma / dSigma) * (psNorm / chiN - 1));
        return new CmaState(generation, newMean, newSigma, c, pc, ps);
    }

    private void requireFits(CmaState state) {
        if (state.dimensions() != n) {
            throw new IllegalArgumentException("a state of " + state.dimensions() + " dimensions for " + n);
        }
    }

    /** C = B diag(D²) Bᵀ: B's columns the eigenvectors, D the square roots of the eigenvalues. */
    private record Eigen(double[][] vectors, double[] sqrtValues) {
        static Eigen of(double[][] covariance) {
            RealMatrix c = new Array2DRowRealMatrix(covariance, false);
            EigenDecompositionSymmetric eigen = new EigenDecompositionSymmetric(c);
            double[] values = eigen.getEigenvalues();
            double[] roots = new double[values.length];
            for (int i = 0; i < values.length; i++) {
                // Rounding can leave a tiny eigenvalue below 0; a floor keeps D invertible.
                roots[i] = Math.sqrt(Math.max(values[i], 1e-300));
            }
            return new Eigen(eigen.getV().getData(), roots);
        }
    }

    @Override
    public String toString() {
        return "CMA-ES n=" + n + " lambda=" + lambda + " mu=" + mu + " weights=" + Arrays.toString(weights);
    }
}
