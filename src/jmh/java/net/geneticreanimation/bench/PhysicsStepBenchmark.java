package net.geneticreanimation.bench;

import java.util.concurrent.TimeUnit;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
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

/**
 * One step of the worm world, two ways: the physics alone (open-loop, fed the rest angles a
 * full trial recorded) and a full trial step (physics, soundness check, sensors, brain and
 * servo). Both walk through a whole 4000-step life and start a fresh world at its end, so they
 * see the same mix of states; building the world adds about 0.15 ms per 4000 steps to both.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class PhysicsStepBenchmark {
    private static final int LIFESPAN = 4000;

    private PhysicsSettings physics;
    private Genome genome;
    private RestAngleRecording recording;
    private OpenLoopReplay replay;
    private Trial trial;

    @Setup
    public void setUp() {
        physics = RunConfig.defaults().physics();
        genome = EvaluationBench.sampleGenomes(1, 1).get(0);
        recording = OpenLoopReplay.record(genome, physics, LIFESPAN);
        replay = new OpenLoopReplay(recording, physics);
        trial = new Trial(genome, physics, Blueprint.ORIGINAL);
    }

    @Benchmark
    public int physicsStep() {
        if (replay.advance(1) == 0) {
            replay = new OpenLoopReplay(recording, physics);
        }
        return replay.steps();
    }

    @Benchmark
    public int trialStep() {
        if (trial.steps() == recording.steps() || trial.advance(1) == 0) {
            trial = new Trial(genome, physics, Blueprint.ORIGINAL);
        }
        return trial.steps();
    }
}
