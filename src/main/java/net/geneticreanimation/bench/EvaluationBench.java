package net.geneticreanimation.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.Consumer;
import java.util.function.IntToDoubleFunction;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.ParallelEvaluator;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;

/**
 * Measures evaluations against the physics floor, side by side: in every repetition the same
 * genomes are (1) re-stepped open-loop from their recorded rest angles, (2) evaluated in full
 * on this thread, and (3) evaluated in full by a {@link ParallelEvaluator} on all threads. The
 * three do the same physics work, so their ratios are our overhead and the parallel speed-up.
 * Allocation is counted on this thread during (1) and (2); collections during all of it.
 *
 * <p>Not thread-safe: one thread runs it.
 */
public final class EvaluationBench {
    private final BenchSettings settings;
    private final Consumer<String> progress;

    public EvaluationBench(BenchSettings settings, Consumer<String> progress) {
        this.settings = settings;
        this.progress = progress;
    }

    /** The figures of one evaluation benchmark; rates are per second, allocations in bytes. */
    public record Figures(int evaluations, long stepsPerRound, Spread floorStepsPerSecond,
                          Spread stepsPerSecondOneThread, Spread evaluationsPerSecondOneThread,
                          Spread evaluationsPerSecondAllThreads, Spread overhead, Spread speedUp,
                          Spread efficiency, double overheadBestOfRounds, double efficiencyBestOfRounds,
                          boolean identicalResults, double bytesPerEvaluation,
                          double bytesPerWorld, double bytesPerStepEvaluation, double bytesPerStepFloor,
                          long collections, long fullCollections, double contactsPerStep) {
    }

    /** Uniform random genomes of the original worm, like a first generation, from the seed alone. */
    public static List<Genome> sampleGenomes(int count, long seed) {
        return sampleGenomes(count, seed, Blueprint.ORIGINAL);
    }

    /** Uniform random genomes for {@code blueprint}, like a first generation, from the seed alone. */
    public static List<Genome> sampleGenomes(int count, long seed, Blueprint blueprint) {
        return Genome.randomPopulation(count, blueprint.genomeLength(), new SplittableRandom(seed));
    }

    public Figures run() throws InterruptedException {
        PhysicsSettings physics = settings.physics();
        List<Genome> genomes = settings.genomes();
        progress.accept("recording rest angles of " + genomes.size() + " evaluations");
        List<RestAngleRecording> recordings = new ArrayList<>(genomes.size());
        long stepsPerRound = 0;
        long contacts = 0;
        for (Genome genome : genomes) {
            RestAngleRecording recording = OpenLoopReplay.record(genome, physics, settings.blueprint(), settings.lifespan());
            recordings.add(recording);
            stepsPerRound += recording.steps();
            contacts += recording.contacts();
        }
        List<Score> expected = recordings.stream().map(RestAngleRecording::score).toList();
        int rounds = settings.warmups() + settings.repetitions();
        Meter floor = new Meter(rounds, genomes.size());
        Meter one = new Meter(rounds, genomes.size());
        Meter all = new Meter(rounds, 1);
        boolean identical = true;
        long collectionsBefore = 0;
        long fullBefore = 0;
        try (ParallelEvaluator parallel = new ParallelEvaluator(physics, settings.blueprint(), settings.lifespan(),
                settings.threads())) {
            for (int round = 0; round < rounds; round++) {
                boolean warmup = round < settings.warmups();
                progress.accept(warmup ? "warm-up round " + (round + 1) + " of " + settings.warmups()
                        : "evaluation round " + (round - settings.warmups() + 1) + " of " + settings.repetitions());
                if (round == settings.warmups()) {
                    collectionsBefore = MemoryCounters.collections();
                    fullBefore = MemoryCounters.fullCollections();
                }
                List<Score> scores = new ArrayList<>(genomes.size());
                for (int g = 0; g < genomes.size(); g++) {
                    // Floor and full evaluation of each genome back to back, in alternating order,
                    // so that noise from other work on the machine falls on both alike.
                    RestAngleRecording recording = recordings.get(g);
                    Genome genome = genomes.get(g);
                    if (g % 2 == 0) {
                        floor.measure(round, g, () -> replay(recording, physics, settings.blueprint()));
                        scores.add(one.measure(round, g, () -> evaluate(genome)));
                    } else {
                        scores.add(one.measure(round, g, () -> evaluate(genome)));
                        floor.measure(round, g, () -> replay(recording, physics, settings.blueprint()));
                    }
                }
                List<Score> parallelScores = all.measure(round, 0, () -> evaluateInParallel(parallel, genomes));
                identical &= scores.equals(expected) && parallelScores.equals(expected);
            }
        }
        long collections = MemoryCounters.collections() - collectionsBefore;
        long full = MemoryCounters.fullCollections() - fullBefore;
        int measured = settings.repetitions() * genomes.size();
        double bytesPerWorld = bytesPerWorld(genomes, physics, settings.blueprint());
        double stepsPerEvaluation = (double) stepsPerRound / genomes.size();
        double bytesPerEvaluation = (double) one.measuredBytes() / measured;
        double bytesPerFloorEvaluation = (double) floor.measuredBytes() / measured;
        double[] floorNs = floor.measuredNanos();
        double[] oneNs = one.measuredNanos();
        double[] allNs = all.measuredNanos();
        return new Figures(genomes.size(), stepsPerRound,
                rates(stepsPerRound, floorNs), rates(stepsPerRound, oneNs), rates(genomes.size(), oneNs),
                rates(genomes.size(), allNs),
                perRound(oneNs, r -> 1 - floorNs[r] / oneNs[r]),
                perRound(oneNs, r -> oneNs[r] / allNs[r]),
                perRound(oneNs, r -> oneNs[r] / allNs[r] / settings.threads()),
                1 - floor.bestNanos() / one.bestNanos(), one.bestNanos() / all.bestNanos() / settings.threads(),
                identical, bytesPerEvaluation, bytesPerWorld,
                (bytesPerEvaluation - bytesPerWorld) / stepsPerEvaluation,
                (bytesPerFloorEvaluation - bytesPerWorld) / stepsPerEvaluation,
                collections, full, stepsPerRound == 0 ? 0 : (double) contacts / stepsPerRound);
    }

    /**
     * Times of each item (a genome, or a whole batch) in each round, and bytes allocated by this
     * thread summed over the measured rounds (the first {@code warmups} rounds are left out).
     */
    private final class Meter {
        private final long[][] nanos;
        private long measuredBytes;

        Meter(int rounds, int items) {
            nanos = new long[rounds][items];
        }

        <T> T measure(int round, int item, Work<T> work) throws InterruptedException {
            long allocated = MemoryCounters.allocatedByThisThread();
            long start = System.nanoTime();
            T result = work.run();
            nanos[round][item] = System.nanoTime() - start;
            if (round >= settings.warmups()) {
                measuredBytes += MemoryCounters.allocatedByThisThread() - allocated;
            }
            return result;
        }

        /** Each measured round's total time. */
        double[] measuredNanos() {
            return Arrays.stream(nanos, settings.warmups(), nanos.length)
                    .mapToDouble(round -> Arrays.stream(round).sum()).toArray();
        }

        /**
         * The sum over items of each item's fastest measured time: noise from other work on the
         * machine only ever adds time, so this is the least disturbed estimate.
         */
        double bestNanos() {
            double sum = 0;
            for (int item = 0; item < nanos[0].length; item++) {
                long best = Long.MAX_VALUE;
                for (int round = settings.warmups(); round < nanos.length; round++) {
                    best = Math.min(best, nanos[round][item]);
                }
                sum += best;
            }
            return sum;
        }

        long measuredBytes() {
            return measuredBytes;
        }
    }

    @FunctionalInterface
    private interface Work<T> {
        T run() throws InterruptedException;
    }

    private static Void replay(RestAngleRecording recording, PhysicsSettings physics, Blueprint blueprint) {
        new OpenLoopReplay(recording, physics, blueprint).advance(recording.steps());
        return null;
    }

    private Score evaluate(Genome genome) {
        return Trial.evaluate(genome, settings.physics(), settings.blueprint(), settings.lifespan());
    }

    private static List<Score> evaluateInParallel(ParallelEvaluator parallel, List<Genome> genomes)
            throws InterruptedException {
        return parallel.evaluate(genomes, Evaluator.Progress.NONE);
    }

    /** Bytes allocated to build one fresh world with its animal, before any step. */
    private static double bytesPerWorld(List<Genome> genomes, PhysicsSettings physics, Blueprint blueprint) {
        List<Trial> built = new ArrayList<>(genomes.size());
        long bytes = MemoryCounters.allocatedByThisThread();
        for (Genome genome : genomes) {
            built.add(new Trial(genome, physics, blueprint));
        }
        return (double) (MemoryCounters.allocatedByThisThread() - bytes) / built.size();
    }

    private static Spread rates(double work, double[] nanos) {
        double[] rates = new double[nanos.length];
        for (int r = 0; r < nanos.length; r++) {
            rates[r] = work / (nanos[r] / 1e9);
        }
        return Spread.of(rates);
    }

    private static Spread perRound(double[] rounds, IntToDoubleFunction figure) {
        double[] values = new double[rounds.length];
        for (int r = 0; r < rounds.length; r++) {
            values[r] = figure.applyAsDouble(r);
        }
        return Spread.of(values);
    }
}
