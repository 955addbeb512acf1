package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.creature.Worm;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * The measurement behind the physics setting ranges (docs/reliability.md): extreme genomes
 * live whole lives at every corner of the allowed ranges, with the strongest servo allowed;
 * it prints how many simulations broke. Takes about half a minute, so it is a program, not a
 * test: see docs/reliability.md for the command.
 */
public final class StabilitySweep {
    private static final int LIFESPAN = 4000;

    private StabilitySweep() {
    }

    public static void main(String[] args) {
        List<Genome> genomes = new ArrayList<>(BrokenPhysicsTest.extremeGenomes());
        SplittableRandom random = new SplittableRandom(1);
        for (int k = 0; k < 6; k++) {
            double[] signs = new double[Blueprint.ORIGINAL.genomeLength()];
            for (int i = 0; i < signs.length; i++) {
                signs[i] = random.nextBoolean() ? 1 : -1;
            }
            genomes.add(new Genome(signs));
        }
        System.out.printf("%d genomes (weights all +-1), %d steps each%n", genomes.size(), LIFESPAN);
        sweep("servo, inside the allowed ranges", corners(JointKind.SERVO), genomes);
        sweep("original, inside the allowed ranges", corners(JointKind.ORIGINAL), genomes);
        sweep("revolute-spring, inside the allowed ranges", corners(JointKind.REVOLUTE_SPRING), genomes);
        for (JointKind joint : JointKind.values()) {
            sweep(joint.key() + ", strongest joint and bristles", corners(joint).stream()
                    .map(p -> p.withSetae(Setae.MAX_RATIO).withJointStrength(strongest(p), false)).toList(), genomes);
        }
    }

    /** The strongest joint strength allowed at {@code physics}: the servo's torque cap is at its top already. */
    private static double strongest(PhysicsSettings physics) {
        return physics.joint() == JointKind.SERVO ? 1 : PhysicsSettings.MAX_JOINT_STRENGTH;
    }

    /** Every combination of the extremes of each setting for {@code joint}, with the strongest servo. */
    private static List<PhysicsSettings> corners(JointKind joint) {
        double torque = PhysicsSettings.MAX_SERVO_TORQUE;
        List<PhysicsSettings> corners = new ArrayList<>();
        for (double scale : new double[] {PhysicsSettings.MIN_METRES_PER_PIXEL, PhysicsSettings.MAX_METRES_PER_PIXEL}) {
            for (double step : new double[] {PhysicsSettings.MIN_TIME_STEP, 1.0 / 60, PhysicsSettings.MAX_TIME_STEP}) {
                for (double gravity : new double[] {0, 1000}) {
                    for (int iterations : new int[] {1, 20}) {
                        for (double friction : new double[] {0, 10}) {
                            // Only the servo uses the gain.
                            for (double gain : joint == JointKind.SERVO ? new double[] {0.01, 1000} : new double[] {5}) {
                                corners.add(new PhysicsSettings(scale, step, iterations, iterations, gravity,
                                        friction, joint, gain, torque, false, ModelVersion.NEWEST, 1, 1, false));
                            }
                        }
                    }
                }
            }
        }
        return corners;
    }

    private static void sweep(String name, List<PhysicsSettings> settings, List<Genome> genomes) {
        int failed = 0;
        double farthest = 0;
        for (PhysicsSettings physics : settings) {
            int failedHere = 0;
            for (Genome genome : genomes) {
                Score score = Trial.evaluate(genome, physics, Blueprint.ORIGINAL, LIFESPAN);
                if (score.failed()) {
                    failedHere++;
                } else {
                    farthest = Math.max(farthest, Math.abs(score.fitness()));
                }
            }
            if (failedHere > 0) {
                System.out.printf("    %2d of %d broke at %s%n", failedHere, genomes.size(), physics);
            }
            failed += failedHere;
        }
        System.out.printf("%s: %d settings x %d genomes, %d broke; farthest sound worm %.0f px (bound %.0f)%n",
                name, settings.size(), genomes.size(), failed, farthest, Trial.SANE_BOUND_PX);
    }
}
