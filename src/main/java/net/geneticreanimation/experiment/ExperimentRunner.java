package net.geneticreanimation.experiment;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;

/**
 * Carries out an experiment's runs, several at once, each on one evaluation thread: on a
 * machine with c cores, c runs of one thread each keep every core busy with no hand-over
 * between threads inside a generation, which is why this scales better than one run on c
 * threads (see docs/performance.md). Each run is an ordinary {@link EvolutionRun} writing an
 * ordinary run folder, so its files are exactly those {@code evolve} writes for its settings,
 * and its folder is taken by the same rule ({@link RunFolder#checkNew}).
 *
 * <p>Runs already finished in the folder are skipped; runs cut short (a killed experiment, a
 * preempted cluster job) are resumed, which ends byte for byte as an uninterrupted run. A folder
 * that holds a run of other settings, or that no new run may take (a stale start, other files), is
 * refused before anything starts.
 *
 * <p>Run it from one thread. Interrupting that thread stops every run; what they finished is on
 * disk. The observer is called from the runs' threads, so it must be thread-safe.
 */
public final class ExperimentRunner {
    private final Experiment experiment;
    private final Path out;
    private final int jobs;
    private final String version;

    /**
     * @param out     the experiment's folder
     * @param jobs    how many runs at once, at least 1
     * @param version the program version, recorded in each new run's {@code run.properties}
     */
    public ExperimentRunner(Experiment experiment, Path out, int jobs, String version) {
        if (jobs < 1) {
            throw new IllegalArgumentException("jobs must be at least 1, was " + jobs);
        }
        this.experiment = experiment;
        this.out = out;
        this.jobs = jobs;
        this.version = version;
    }

    /** Hears of the experiment's progress; called from the runs' threads (except {@link #planned}). */
    public interface Observer {
        /**
         * Before any run starts: {@code runs} runs in all, {@code finished} of them already done;
         * {@code generations} in all, {@code generationsDone} of them already on disk.
         */
        default void planned(int runs, int finished, long generations, long generationsDone) {
        }

        /** One more generation of {@code task} is on disk. */
        default void generationDone(Experiment.Task task, int number) {
        }

        /** {@code task} has finished. */
        default void runDone(Experiment.Task task) {
        }
    }

    /** Where one run stands before the experiment starts. */
    private record Plan(Experiment.Task task, RunConfig config, int nextGeneration) {
    }

    /**
     * Carries out every run not yet finished.
     *
     * @return how many runs were carried out (started or resumed)
     * @throws InputFileException      if a run's folder holds another run, or is damaged
     * @throws IOException             if a file cannot be written
     * @throws InterruptedException    if the calling thread was interrupted: the runs stopped
     */
    public int run(Observer observer) throws IOException, InterruptedException, InputFileException,
            InvalidSettingException {
        List<Plan> plans = new ArrayList<>();
        int finished = 0;
        long generationsDone = 0;
        List<Experiment.Task> tasks = experiment.tasks();
        for (Experiment.Task task : tasks) {
            Plan plan = plan(task);
            generationsDone += plan.nextGeneration();
            if (plan.nextGeneration() >= experiment.generations()) {
                finished++;
            } else {
                plans.add(plan);
            }
        }
        observer.planned(tasks.size(), finished, (long) tasks.size() * experiment.generations(), generationsDone);
        if (plans.isEmpty()) {
            return 0;
        }
        AtomicInteger threadNumber = new AtomicInteger();
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(jobs, plans.size()), task -> {
            Thread thread = new Thread(task, "experiment-run-" + threadNumber.incrementAndGet());
            thread.setDaemon(true);
            return thread;
        });
        try {
            List<Future<?>> futures = new ArrayList<>();
            for (Plan plan : plans) {
                futures.add(pool.submit(() -> {
                    carryOut(plan, observer);
                    return null;
                }));
            }
            for (Future<?> future : futures) {
                future.get();
            }
            return plans.size();
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof IOException io) {
                throw io;
            } else if (cause instanceof InterruptedException interrupted) {
                throw interrupted;
            } else if (cause instanceof InputFileException input) {
                throw input;
            } else if (cause instanceof InvalidSettingException invalid) {
                throw invalid;
            } else if (cause instanceof RuntimeException runtime) {
                throw runtime;
            } else if (cause instanceof Error error) {
                throw error;
            }
            throw new IllegalStateException(cause);
        } finally {
            pool.shutdownNow();
            // Let interrupted runs finish the file they are writing (atomic: they keep it whole or leave it).
            boolean stopped = pool.awaitTermination(1, TimeUnit.MINUTES);
            if (!stopped) {
                throw new IOException(out + ": runs did not stop within a minute of being asked");
            }
        }
    }

    /** What the folder of {@code task} holds; refuses a folder of another run, or one no new run may take. */
    private Plan plan(Experiment.Task task) throws InputFileException, InvalidSettingException, IOException {
        RunConfig config = experiment.config(task);
        Path folder = task.folder(out);
        if (!Files.exists(folder.resolve(RunFolder.SETTINGS))) {
            RunFolder.checkNew(folder);
            return new Plan(task, config, 0);
        }
        ResumePoint point = ResumePoint.read(folder);
        if (!point.config().equals(config)) {
            throw new InputFileException(folder.resolve(RunFolder.SETTINGS), 0, "holds a run of other settings than"
                    + " arm '" + task.arm().name() + "' with seed " + task.seed() + " of " + experiment.file()
                    + " (was the file changed?); move the folder away, or use another --out");
        }
        return new Plan(task, config, point.nextGeneration());
    }

    private void carryOut(Plan plan, Observer observer) throws IOException, InterruptedException,
            InputFileException, InvalidSettingException {
        Experiment.Task task = plan.task();
        Path directory = task.folder(out);
        EvolutionRun.Observer progress = new EvolutionRun.Observer() {
            @Override
            public void generationDone(Generation generation) {
                observer.generationDone(task, generation.number());
            }
        };
        if (!Files.exists(directory.resolve(RunFolder.SETTINGS))) {
            RunFolder folder = RunFolder.create(directory, plan.config(), version);
            new EvolutionRun(RunStart.fresh(plan.config(), folder), 1).evolve(progress);
        } else {
            new EvolutionRun(RunStart.saved(ResumePoint.read(directory)), 1).evolve(progress);
        }
        observer.runDone(task);
    }
}
