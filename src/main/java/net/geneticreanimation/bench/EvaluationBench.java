package net.geneticreanimation.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.Consumer;
import net.geneticreanimation.creature.Worm;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.MotorRecording;
import net.geneticreanimation.sim.OpenLoopReplay;
import net.geneticreanimation.sim.ParallelEvaluator;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;

/**
 * Measures evaluations against the physics floor, side by side: in every repetition the same
 * genomes are (1) re-stepped open-loop from their recorded motor speeds, (2) evaluated in full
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
                          Spread efficiency, boolean identicalResults, double bytesPerEvaluation,
                          double bytesPerWorld, double bytesPerStepEvaluation, double bytesPerStepFloor,
                          long collections, long fullCollections) {
    }

    /** The benchmark's genomes: uniform random, like a first generation, from the seed alone. */
    public static List<Genome> sampleGenomes(int count, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        List<Genome> genomes = new ArrayList<>(count);
        for (int i = 0; i < count; i++) {
            genomes.add(Genome.random(Worm.GENOME_LENGTH, random.split()));
        }
        return genomes;
    }

    public Figures run() throws InterruptedException {
        PhysicsSettings physics = settings.physics();
        int lifespan = settings.lifespan();
        List<Genome> genomes = sampleGenomes(settings.genomes(), settings.genomeSeed());
        progress.accept("recording motor speeds of " + genomes.size() + " evaluations");
        List<MotorRecording> recordings = new ArrayList<>(genomes.size());
        long stepsPerRound = 0;
        for (Genome genome : genomes) {
            MotorRecording recording = OpenLoopReplay.record(genome, physics, lifespan);
            recordings.add(recording);
            stepsPerRound += recording.steps();
        }
        List<Score> expected = recordings.stream().map(MotorRecording::score).toList();
        boolean identical = true;
        try (ParallelEvaluator parallel = new ParallelEvaluator(physics, lifespan, settings.threads())) {
            for (int round = 0; round < settings.warmups(); round++) {
                progress.accept("warm-up round " + (round + 1) + " of " + settings.warmups());
                replayAll(recordings, physics);
                identical &= evaluateAll(genomes).equals(expected);
                identical &= parallel.evaluate(genomes, Evaluator.Progress.NONE).equals(expected);
            }
            int reps = settings.repetitions();
            double[] floorNs = new double[reps];
            double[] oneNs = new double[reps];
            double[] allNs = new double[reps];
            long floorBytes = 0;
            long oneBytes = 0;
            long collectionsBefore = MemoryCounters.collections();
            long fullBefore = MemoryCounters.fullCollections();
            for (int r = 0; r < reps; r++) {
                progress.accept("evaluation round " + (r + 1) + " of " + reps);
                long bytes = MemoryCounters.allocatedByThisThread();
                long start = System.nanoTime();
                replayAll(recordings, physics);
                floorNs[r] = System.nanoTime() - start;
                floorBytes += MemoryCounters.allocatedByThisThread() - bytes;

                bytes = MemoryCounters.allocatedByThisThread();
                start = System.nanoTime();
                List<Score> one = evaluateAll(genomes);
                oneNs[r] = System.nanoTime() - start;
                oneBytes += MemoryCounters.allocatedByThisThread() - bytes;

                start = System.nanoTime();
                List<Score> all = parallel.evaluate(genomes, Evaluator.Progress.NONE);
                allNs[r] = System.nanoTime() - start;
                identical &= one.equals(expected) && all.equals(expected);
            }
            long collections = MemoryCounters.collections() - collectionsBefore;
            long full = MemoryCounters.fullCollections() - fullBefore;
            double evaluations = genomes.size();
            double bytesPerEvaluation = (double) oneBytes / (reps * evaluations);
            double bytesPerWorld = bytesPerWorld(genomes, physics);
            double stepsPerEvaluation = stepsPerRound / evaluations;
            return new Figures(genomes.size(), stepsPerRound,
                    rates(stepsPerRound, floorNs), rates(stepsPerRound, oneNs), rates(evaluations, oneNs),
                    rates(evaluations, allNs),
                    perRound(reps, r -> 1 - floorNs[r] / oneNs[r]),
                    perRound(reps, r -> oneNs[r] / allNs[r]),
                    perRound(reps, r -> oneNs[r] / allNs[r] / settings.threads()),
                    identical, bytesPerEvaluation, bytesPerWorld,
                    (bytesPerEvaluation - bytesPerWorld) / stepsPerEvaluation,
                    ((double) floorBytes / (reps * evaluations) - bytesPerWorld) / stepsPerEvaluation,
                    collections, full);
        }
    }

    private static void replayAll(List<MotorRecording> recordings, PhysicsSettings physics) {
        for (MotorRecording recording : recordings) {
            new OpenLoopReplay(recording, physics).advance(recording.steps());
        }
    }

    private List<Score> evaluateAll(List<Genome> genomes) {
        List<Score> scores = new ArrayList<>(genomes.size());
        for (Genome genome : genomes) {
            scores.add(Trial.evaluate(genome, settings.physics(), settings.lifespan()));
        }
        return scores;
    }

    /** Bytes allocated to build one fresh world with its worm, before any step. */
    private static double bytesPerWorld(List<Genome> genomes, PhysicsSettings physics) {
        List<Trial> built = new ArrayList<>(genomes.size());
        long bytes = MemoryCounters.allocatedByThisThread();
        for (Genome genome : genomes) {
            built.add(new Trial(genome, physics));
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

    private static Spread perRound(int rounds, java.util.function.IntToDoubleFunction figure) {
        double[] values = new double[rounds];
        for (int r = 0; r < rounds; r++) {
            values[r] = figure.applyAsDouble(r);
        }
        return Spread.of(values);
    }
}
