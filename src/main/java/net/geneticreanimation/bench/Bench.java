package net.geneticreanimation.bench;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import net.geneticreanimation.io.InputFileException;

/**
 * One whole benchmark run, in the order that keeps the figures comparable: evaluations
 * against the physics floor first (on a warmed-up JVM), then whole generations, then, if
 * asked, the jbox2d settings. Not thread-safe: one thread runs it.
 */
public final class Bench {
    private final BenchSettings settings;
    private final Consumer<String> progress;

    /** @param progress told what is being measured, for a progress display */
    public Bench(BenchSettings settings, Consumer<String> progress) {
        this.settings = settings;
        this.progress = progress;
    }

    public BenchReport run(boolean compareSolverSettings)
            throws IOException, InterruptedException, InputFileException {
        double loadBefore = MemoryCounters.systemLoadAverage();
        EvaluationBench.Figures evaluation = new EvaluationBench(settings, progress).run();
        GenerationBench generations = new GenerationBench(settings);
        int population = settings.ga().populationSize();
        String animals = settings.blueprint().body().plural();
        progress.accept("generations of " + population + " " + animals + ", " + settings.lifespan() + " steps");
        GenerationBench.Figures defaultGeneration = generations.run(population, settings.lifespan(),
                settings.repetitions(), settings.threads());
        progress.accept("generations of " + population + " " + animals + ", " + settings.lifespan() + " steps, 1 thread");
        GenerationBench.Figures defaultGenerationOneThread = generations.run(population, settings.lifespan(),
                settings.repetitions(), 1);
        List<GenerationBench.Figures> scaling = new ArrayList<>();
        for (int size : settings.scalingPopulations()) {
            progress.accept("generations of " + size + " " + animals + ", " + settings.scalingLifespan() + " steps");
            scaling.add(generations.run(size, settings.scalingLifespan(), settings.repetitions(), settings.threads()));
        }
        List<SolverComparison.Figures> solver = compareSolverSettings
                ? new SolverComparison(settings, progress).run() : List.of();
        return new BenchReport(settings, Runtime.getRuntime().availableProcessors(),
                System.getProperty("java.version"), loadBefore, MemoryCounters.systemLoadAverage(), evaluation,
                defaultGeneration, defaultGenerationOneThread, scaling, solver);
    }
}
