package net.geneticreanimation.bench;

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import net.geneticreanimation.brain.Brain;
import net.geneticreanimation.creature.BodyDefinition;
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

/** One physics step's worth of thinking: the brain reads four sensors and runs its two updates. */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class BrainBenchmark {
    /** Sensor readings cycled through, so the inputs vary as a moving worm's do. */
    private static final int READINGS = 64;

    private Brain brain;
    private double[][] readings;
    private int next;

    @Setup
    public void setUp() {
        brain = new Brain(EvaluationBench.sampleGenomes(1, 1).get(0).genes());
        SplittableRandom random = new SplittableRandom(2);
        readings = new double[READINGS][BodyDefinition.WORM.jointCount()];
        for (double[] reading : readings) {
            for (int i = 0; i < reading.length; i++) {
                reading[i] = random.nextDouble(-15, 15);
            }
        }
    }

    @Benchmark
    public double think() {
        brain.think(readings[next]);
        next = (next + 1) % READINGS;
        return brain.targetAngle(0);
    }
}
