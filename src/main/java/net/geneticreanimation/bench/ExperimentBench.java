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
     * @param oneAtATimeSeconds the runs one after the other
     * @param atOnceSeconds     the same runs, {@code jobs} at once
     */
    public record Figures(int runs, int generations, int jobs, Spread oneAtATimeSeconds, Spread atOnceSeconds) {
        /** How many times faster the runs went at once (medians). */
        public double speedUp() {
            return oneAtATimeSeconds.median() / atOnceSeconds.median();
        }

        /** The speed-up as a share of the ideal one, {@code jobs} times. */
        public double efficiency() {
            return speedUp() / jobs;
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
        double[] oneAtATime = new double[repetitions];
        double[] atOnce = new double[repetitions];
        for (int round = -warmups; round < repetitions; round++) {
            double single = seconds(experiment, 1);
            double parallel = seconds(experiment, jobs);
            if (round >= 0) {
                oneAtATime[round] = single;
                atOnce[round] = parallel;
            }
        }
        return new Figures(runs, generations, jobs, Spread.of(oneAtATime), Spread.of(atOnce));
    }

    private static double seconds(Experiment experiment, int jobs)
            throws IOException, InterruptedException, InputFileException, InvalidSettingException {
        Path directory = Files.createTempDirectory("bench-experiment");
        try {
            long start = System.nanoTime();
            new ExperimentRunner(experiment, directory, jobs, "bench").run(new ExperimentRunner.Observer() {
            });
            return (System.nanoTime() - start) / 1e9;
        } finally {
            try (Stream<Path> files = Files.walk(directory)) {
                for (Path file : files.sorted(Comparator.reverseOrder()).toList()) {
                    Files.deleteIfExists(file);
                }
            }
        }
    }
}
