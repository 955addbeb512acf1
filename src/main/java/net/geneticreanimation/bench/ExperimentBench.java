package net.geneticreanimation.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;
import net.geneticreanimation.experiment.Arm;
import net.geneticreanimation.experiment.Experiment;
import net.geneticreanimation.experiment.ExperimentRunner;
import net.geneticreanimation.experiment.Seeds;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.SettingValues;

/**
 * How much faster an experiment's runs go several at once: the same runs (one arm, seeds 1..n)
 * carried out by {@link ExperimentRunner} one at a time and then {@code jobs} at a time, each
 * run on one evaluation thread, writing real run folders (temporary ones, deleted afterwards).
 * The rounds alternate the two ways, so a change in the machine's load hits both alike.
 *
 * <p>Not thread-safe: one thread runs it.
 */
public final class ExperimentBench {
    /**
     * @param oneAtATimeSeconds    the runs one after the other, wall-clock
     * @param atOnceSeconds        the same runs, {@code jobs} at once, wall-clock
     * @param oneAtATimeCpuSeconds CPU time the process spent on the runs one after the other
     * @param atOnceCpuSeconds     CPU time the process spent on them {@code jobs} at once
     */
    public record Figures(int runs, int generations, int jobs, Spread oneAtATimeSeconds, Spread atOnceSeconds,
                          Spread oneAtATimeCpuSeconds, Spread atOnceCpuSeconds) {
        /** How many times faster the runs went at once (medians). */
        public double speedUp() {
            return oneAtATimeSeconds.median() / atOnceSeconds.median();
        }

        /** The speed-up as a share of the ideal one, {@code jobs} times. */
        public double efficiency() {
            return speedUp() / jobs;
        }

        /**
         * The CPU time of the runs one at a time over that of the same runs at once (medians): 1
         * when running together costs the runs nothing (no waiting, no contention for caches or
         * memory). Unlike the wall-clock speed-up it hardly depends on what else the machine runs,
         * so on a busy machine it tells what the speed-up would be on free cores.
         */
        public double cpuEfficiency() {
            return oneAtATimeCpuSeconds.median() / atOnceCpuSeconds.median();
        }
    }

    private ExperimentBench() {
    }

    /**
     * Times {@code repetitions} rounds (after {@code warmups} unmeasured ones) of {@code runs}
     * runs of {@code generations} generations with the settings {@code base}.
     */
    public static Figures run(SettingValues base, int runs, int generations, int jobs, int warmups, int repetitions)
            throws IOException, InterruptedException, InputFileException, InvalidSettingException {
        Experiment experiment = new Experiment(Path.of("bench"), base,
                List.of(new Arm("bench", SettingValues.empty(), List.of())), new Seeds(1, runs), generations);
        double[][] oneAtATime = new double[2][repetitions];
        double[][] atOnce = new double[2][repetitions];
        for (int round = -warmups; round < repetitions; round++) {
            double[] single = seconds(experiment, 1);
            double[] parallel = seconds(experiment, jobs);
            if (round >= 0) {
                for (int k = 0; k < 2; k++) {
                    oneAtATime[k][round] = single[k];
                    atOnce[k][round] = parallel[k];
                }
            }
        }
        return new Figures(runs, generations, jobs, Spread.of(oneAtATime[0]), Spread.of(atOnce[0]),
                Spread.of(oneAtATime[1]), Spread.of(atOnce[1]));
    }

    /** Wall-clock and process CPU seconds of carrying out the experiment with {@code jobs} runs at once. */
    private static double[] seconds(Experiment experiment, int jobs)
            throws IOException, InterruptedException, InputFileException, InvalidSettingException {
        Path directory = Files.createTempDirectory("bench-experiment");
        try {
            long cpuStart = MemoryCounters.processCpuNanos();
            long start = System.nanoTime();
            new ExperimentRunner(experiment, directory, jobs, "bench").run(new ExperimentRunner.Observer() {
            });
            return new double[] {(System.nanoTime() - start) / 1e9, (MemoryCounters.processCpuNanos() - cpuStart) / 1e9};
        } finally {
            try (Stream<Path> files = Files.walk(directory)) {
                for (Path file : files.sorted(Comparator.reverseOrder()).toList()) {
                    Files.deleteIfExists(file);
                }
            }
        }
    }
}
