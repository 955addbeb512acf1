package net.geneticreanimation.bench;

import java.util.concurrent.TimeUnit;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Trial;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/** One whole evaluation with the built-in settings: a fresh world and worm, 4000 steps, the score. */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class EvaluationBenchmark {
    private PhysicsSettings physics;
    private int lifespan;
    private Genome genome;

    @Setup
    public void setUp() {
        RunConfig defaults = RunConfig.defaults();
        physics = defaults.physics();
        lifespan = defaults.lifespan();
        genome = EvaluationBench.sampleGenomes(1, 1).get(0);
    }

    @Benchmark
    public Score evaluate() {
        return Trial.evaluate(genome, physics, Blueprint.ORIGINAL, lifespan);
    }
}
