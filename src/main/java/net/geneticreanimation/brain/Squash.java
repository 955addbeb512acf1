package net.geneticreanimation.brain;

/**
 * The original's squashing function, s(x) = 2 / (1 + e^(-2x)) - 1, which equals tanh(x).
 *
 * <p>It uses {@link StrictMath#exp} rather than {@link Math#exp}: the latter may be replaced by
 * a CPU intrinsic and differs in the last bit on about one argument in ten, which would make
 * results depend on the JVM and the processor. Stateless and thread-safe.
 */
public final class Squash {
    private Squash() {
    }

    /** The squashed value of {@code x}, in [-1, 1]; saturates cleanly for huge |x|. */
    public static double apply(double x) {
        return 2.0 / (1.0 + StrictMath.exp(-2.0 * x)) - 1.0;
    }
}
