package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import org.jbox2d.common.MathUtils;
import org.jbox2d.common.Settings;
import org.junit.jupiter.api.Test;

/**
 * Whether this platform (CPU, operating system, JVM) gives the same bits as the one the
 * project's results were recorded on. Java's float and double arithmetic is IEEE 754 exact on
 * every JVM since Java 17; what could differ is a library function whose result the JVM may take
 * from the CPU. If one of these tests fails, results on this platform differ from recorded
 * ones (see docs/reliability.md), even though each platform is still deterministic in itself.
 */
class PlatformDeterminismTest {
    /**
     * jbox2d rotates bodies with a sine table it fills with {@code Math.sin}, which the JVM may
     * compute with CPU-specific code; here it must equal the platform-independent
     * {@code StrictMath.sin}, rounded to float as jbox2d rounds it.
     */
    @Test
    void jbox2dsSineTableEqualsThePlatformIndependentSine() {
        float[] table = MathUtils.sinLUT;
        int differing = 0;
        for (int i = 0; i < table.length; i++) {
            float strict = (float) StrictMath.sin((double) ((float) i * Settings.SINCOS_LUT_PRECISION));
            if (Float.floatToIntBits(strict) != Float.floatToIntBits(table[i])) {
                differing++;
            }
        }
        assertThat(differing).as("entries of %d differing from StrictMath.sin", table.length).isZero();
    }

    /**
     * Fitness of whole lives at the original's settings (spelled out, so that a change of the
     * built-in defaults does not move them), as recorded with Java 17 and 25 on x86-64. A
     * deliberate change of the model changes them too: record them again then.
     */
    @Test
    void wholeLivesGiveTheRecordedBits() {
        SplittableRandom random = new SplittableRandom(2009);
        List<Genome> genomes = new ArrayList<>();
        for (int i = 0; i < 4; i++) {
            genomes.add(Genome.random(Blueprint.ORIGINAL.genomeLength(), random));
        }
        double[] alternating = new double[Blueprint.ORIGINAL.genomeLength()];
        for (int i = 0; i < alternating.length; i++) {
            alternating[i] = i % 2 == 0 ? 1 : -1;
        }
        genomes.add(new Genome(alternating));
        // Model 1's servo, as every run before model versions were recorded.
        PhysicsSettings physics = RunConfig.defaults().physics().withJoint(JointKind.SERVO).withModel(ModelVersion.V1);
        List<Double> fitness = genomes.stream().map(g -> Trial.evaluate(g, physics,
                Blueprint.ORIGINAL.forJoint(physics.joint()), 4000).fitness()).toList();
        assertThat(fitness).containsExactly(-50.287795066833496, -22.916030883789062, -59.64558124542236,
                -45.87559700012207, -51.036953926086426);
    }
}
