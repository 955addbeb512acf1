package net.geneticreanimation.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Consumer;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;

/**
 * Measures the jbox2d settings that trade accuracy for speed (solver iterations, continuous
 * collision, sleeping) against the configured physics: the same genomes are evaluated under
 * each variant on this thread, rounds interleaved so that machine noise hits all alike. Speed
 * is evaluations per second; the effect on fitness is how far each genome's fitness moves and
 * whether the genomes keep their order (Spearman's rank correlation), since order is what
 * selection sees.
 *
 * <p>Not thread-safe: one thread runs it.
 */
public final class SolverComparison {
    private final BenchSettings settings;
    private final Consumer<String> progress;

    public SolverComparison(BenchSettings settings, Consumer<String> progress) {
        this.settings = settings;
        this.progress = progress;
    }

    /** One way to run the physics; {@code sleeping} turns jbox2d's sleeping on. */
    public record Variant(String name, PhysicsSettings physics, boolean sleeping) {
        Score evaluate(Genome genome, Blueprint blueprint, int lifespan) {
            return sleeping ? SleepingTrial.evaluate(genome, physics, blueprint, lifespan)
                    : Trial.evaluate(genome, physics, blueprint, lifespan);
        }
    }

    /**
     * A variant's figures next to the configured physics.
     *
     * @param speed            evaluations per second under this variant ÷ under the configured one, per round
     * @param meanFitness      mean fitness over the genomes, px
     * @param meanAbsoluteChange mean |fitness − configured fitness| over the genomes, px
     * @param maxAbsoluteChange  largest such change, px
     * @param changed          genomes whose fitness is not the same bits
     * @param rankCorrelation  Spearman's rank correlation of the fitnesses with the configured ones
     */
    public record Figures(Variant variant, Spread evaluationsPerSecond, Spread speed, double meanFitness,
                          double meanAbsoluteChange, double maxAbsoluteChange, int changed, int failed,
                          double rankCorrelation) {
    }

    /** The configured physics first, then each cheaper or more accurate alternative. */
    public static List<Variant> variants(PhysicsSettings configured) {
        List<Variant> variants = new ArrayList<>();
        variants.add(new Variant("configured " + describe(configured), configured, false));
        variants.add(iterations(configured, 10, 10));
        variants.add(iterations(configured, 8, 3));
        variants.add(new Variant("continuous collision " + (configured.continuousCollision() ? "off" : "on"),
                configured.withContinuousCollision(!configured.continuousCollision()), false));
        variants.add(new Variant("sleeping on", configured, true));
        return variants;
    }

    private static String describe(PhysicsSettings physics) {
        return physics.velocityIterations() + "/" + physics.positionIterations()
                + (physics.continuousCollision() ? " ccd" : "");
    }

    private static Variant iterations(PhysicsSettings p, int velocity, int position) {
        return new Variant("iterations " + velocity + "/" + position, p.withIterations(velocity, position), false);
    }

    public List<Figures> run() {
        List<Variant> variants = variants(settings.physics());
        List<Genome> genomes = settings.genomes();
        int reps = settings.repetitions();
        double[][] nanos = new double[variants.size()][reps];
        double[][] fitness = new double[variants.size()][];
        int[] failed = new int[variants.size()];
        for (int round = -settings.warmups(); round < reps; round++) {
            progress.accept(round < 0 ? "solver comparison: warm-up" : "solver comparison round " + (round + 1)
                    + " of " + reps);
            for (int k = 0; k < variants.size(); k++) {
                // Each round starts with another variant, so that no variant always runs first.
                int v = Math.floorMod(round + k, variants.size());
                long start = System.nanoTime();
                List<Score> scores = evaluate(variants.get(v), genomes);
                long elapsed = System.nanoTime() - start;
                if (round >= 0) {
                    nanos[v][round] = elapsed;
                }
                fitness[v] = scores.stream().mapToDouble(Score::fitness).toArray();
                failed[v] = (int) scores.stream().filter(Score::failed).count();
            }
        }
        List<Figures> figures = new ArrayList<>(variants.size());
        for (int v = 0; v < variants.size(); v++) {
            double[] rates = new double[reps];
            double[] speed = new double[reps];
            for (int r = 0; r < reps; r++) {
                rates[r] = genomes.size() / (nanos[v][r] / 1e9);
                speed[r] = nanos[0][r] / nanos[v][r];
            }
            figures.add(new Figures(variants.get(v), Spread.of(rates), Spread.of(speed),
                    Arrays.stream(fitness[v]).average().orElse(0), meanAbsoluteDifference(fitness[v], fitness[0]),
                    maxAbsoluteDifference(fitness[v], fitness[0]), changed(fitness[v], fitness[0]), failed[v],
                    Ranks.spearman(fitness[v], fitness[0])));
        }
        return figures;
    }

    private List<Score> evaluate(Variant variant, List<Genome> genomes) {
        List<Score> scores = new ArrayList<>(genomes.size());
        for (Genome genome : genomes) {
            scores.add(variant.evaluate(genome, settings.blueprint(), settings.lifespan()));
        }
        return scores;
    }

    private static double meanAbsoluteDifference(double[] a, double[] b) {
        double sum = 0;
        for (int i = 0; i < a.length; i++) {
            sum += Math.abs(a[i] - b[i]);
        }
        return sum / a.length;
    }

    private static double maxAbsoluteDifference(double[] a, double[] b) {
        double max = 0;
        for (int i = 0; i < a.length; i++) {
            max = Math.max(max, Math.abs(a[i] - b[i]));
        }
        return max;
    }

    private static int changed(double[] a, double[] b) {
        int count = 0;
        for (int i = 0; i < a.length; i++) {
            if (Double.compare(a[i], b[i]) != 0) {
                count++;
            }
        }
        return count;
    }
}
