package net.geneticreanimation.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The state of {@link CmaEs} between generations: how many updates it has had, the mean, the
 * step size σ, the covariance matrix C and the evolution paths p_c and p_σ. Immutable: arrays
 * are copied in and out. Its {@link #text} holds every number as Java prints it, so
 * {@link #parse} reads back the same bits.
 */
public record CmaState(int generation, double[] mean, double sigma, double[][] covariance, double[] covariancePath,
                       double[] sigmaPath) {
    public CmaState {
        int n = mean.length;
        if (generation < 0) {
            throw new IllegalArgumentException("generation must be >= 0, was " + generation);
        }
        if (n == 0 || covariance.length != n || covariancePath.length != n || sigmaPath.length != n) {
            throw new IllegalArgumentException("a state needs a mean, an n x n covariance and two paths of n values");
        }
        if (!(sigma > 0) || !Double.isFinite(sigma)) {
            throw new IllegalArgumentException("sigma must be finite and above 0, was " + sigma);
        }
        double[][] c = new double[n][];
        for (int i = 0; i < n; i++) {
            if (covariance[i].length != n) {
                throw new IllegalArgumentException("covariance row " + i + " has " + covariance[i].length + " values");
            }
            c[i] = covariance[i].clone();
        }
        mean = requireFinite(mean.clone());
        covariance = c;
        for (double[] row : covariance) {
            requireFinite(row);
        }
        covariancePath = requireFinite(covariancePath.clone());
        sigmaPath = requireFinite(sigmaPath.clone());
    }

    private static double[] requireFinite(double[] values) {
        for (double value : values) {
            if (!Double.isFinite(value)) {
                throw new IllegalArgumentException("a state holds finite numbers only, was " + value);
            }
        }
        return values;
    }

    public int dimensions() {
        return mean.length;
    }

    @Override
    public double[] mean() {
        return mean.clone();
    }

    @Override
    public double[][] covariance() {
        double[][] copy = new double[covariance.length][];
        for (int i = 0; i < covariance.length; i++) {
            copy[i] = covariance[i].clone();
        }
        return copy;
    }

    @Override
    public double[] covariancePath() {
        return covariancePath.clone();
    }

    @Override
    public double[] sigmaPath() {
        return sigmaPath.clone();
    }

    /** The state as lines {@code key value...}: generation, sigma, mean, p_c, p_sigma, then C row by row. */
    public String text() {
        StringBuilder text = new StringBuilder();
        text.append("generation ").append(generation).append('\n');
        text.append("sigma ").append(sigma).append('\n');
        line(text, "mean", mean);
        line(text, "covariance-path", covariancePath);
        line(text, "sigma-path", sigmaPath);
        for (double[] row : covariance) {
            line(text, "covariance", row);
        }
        return text.toString();
    }

    private static void line(StringBuilder text, String key, double[] values) {
        text.append(key);
        for (double value : values) {
            text.append(' ').append(value);
        }
        text.append('\n');
    }

    /** The state {@link #text} wrote; a problem is an {@link IllegalArgumentException} naming its line. */
    public static CmaState parse(String text) {
        String[] lines = text.split("\n", -1);
        int generation = -1;
        double sigma = Double.NaN;
        double[] mean = null;
        double[] pc = null;
        double[] ps = null;
        List<double[]> rows = new ArrayList<>();
        for (int l = 0; l < lines.length; l++) {
            if (lines[l].isEmpty()) {
                continue;
            }
            String[] words = lines[l].split(" ");
            try {
                double[] values = Arrays.stream(words).skip(1).mapToDouble(Double::parseDouble).toArray();
                switch (words[0]) {
                    case "generation" -> generation = Integer.parseInt(words[1]);
                    case "sigma" -> sigma = values[0];
                    case "mean" -> mean = values;
                    case "covariance-path" -> pc = values;
                    case "sigma-path" -> ps = values;
                    case "covariance" -> rows.add(values);
                    default -> throw new IllegalArgumentException("unknown entry '" + words[0] + "'");
                }
            } catch (RuntimeException e) {
                throw new IllegalArgumentException(String.format(Locale.ROOT, "line %d: %s", l + 1, e.getMessage()), e);
            }
        }
        if (mean == null || pc == null || ps == null) {
            throw new IllegalArgumentException("a state needs a mean and both paths");
        }
        return new CmaState(generation, mean, sigma, rows.toArray(double[][]::new), pc, ps);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CmaState other && generation == other.generation
                && Double.compare(sigma, other.sigma) == 0 && Arrays.equals(mean, other.mean)
                && Arrays.deepEquals(covariance, other.covariance) && Arrays.equals(covariancePath, other.covariancePath)
                && Arrays.equals(sigmaPath, other.sigmaPath);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(mean) * 31 + Double.hashCode(sigma);
    }

    @Override
    public String toString() {
        return "CmaState[generation " + generation + ", sigma " + sigma + "]";
    }
}
