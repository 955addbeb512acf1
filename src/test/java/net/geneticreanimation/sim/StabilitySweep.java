package net.geneticreanimation.sim;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.IntToDoubleFunction;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.creature.Muscle;
import net.geneticreanimation.creature.Sensors;
import net.geneticreanimation.creature.Servo;
import net.geneticreanimation.creature.Setae;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.testing.TestBodies;

/**
 * The measurement behind the physics setting ranges (docs/reliability.md): extreme genomes
 * live whole lives at every corner of the allowed ranges, with the strongest servo allowed;
 * it prints how many simulations broke. Takes about half a minute, so it is a program, not a
 * test: see docs/reliability.md for the command. Arguments name the joints to sweep (all by
 * default), e.g. {@code muscle}; {@code bodies} first sweeps every shipped body and the test
 * bodies (src/test/resources/bodies) with every joint forced to each kind instead.
 */
public final class StabilitySweep {
    private static final int LIFESPAN = 4000;
    private static final PhysicsSettings BASE = RunConfig.defaults().physics();

    private StabilitySweep() {
    }

    public static void main(String[] args) throws InputFileException {
        if (args.length > 0 && args[0].equals("bodies")) {
            List<String> keys = Arrays.stream(JointKind.values()).map(JointKind::key).toList();
            List<String> named = List.of(args).subList(1, args.length);
            List<String> joints = named.stream().filter(keys::contains).toList();
            List<String> bodies = named.stream().filter(name -> !keys.contains(name)).toList();
            sweepBodies(joints.isEmpty() ? keys : joints, bodies);
            return;
        }
        List<Genome> genomes = signGenomes(Blueprint.ORIGINAL);
        Blueprint muscled = Blueprint.ORIGINAL.forJoint(JointKind.MUSCLE);
        List<Genome> muscleGenomes = signGenomes(muscled);
        List<String> joints = args.length == 0 ? List.of("servo", "original", "revolute-spring", "muscle") : List.of(args);
        System.out.printf("%d genomes (weights all +-1), %d steps each%n", genomes.size(), LIFESPAN);
        if (joints.contains("servo")) {
            sweep("servo, inside the allowed ranges", corners(JointKind.SERVO), genomes,
                    Blueprint.ORIGINAL.forJoint(JointKind.SERVO));
        }
        if (joints.contains("original")) {
            sweep("original, inside the allowed ranges", corners(JointKind.ORIGINAL), genomes, Blueprint.ORIGINAL);
        }
        if (joints.contains("revolute-spring")) {
            sweep("revolute-spring, inside the allowed ranges", corners(JointKind.REVOLUTE_SPRING), genomes,
                    Blueprint.ORIGINAL.forJoint(JointKind.REVOLUTE_SPRING));
        }
        if (joints.contains("muscle")) {
            sweep("muscle, inside the allowed ranges, strongest muscles", corners(JointKind.MUSCLE), muscleGenomes,
                    muscled);
        }
        for (JointKind joint : JointKind.values()) {
            if (joints.contains(joint.key())) {
                boolean muscle = joint == JointKind.MUSCLE;
                sweep(joint.key() + ", strongest joint and bristles", corners(joint).stream()
                        .map(p -> p.withSetae(Setae.MAX_RATIO).withJointStrength(strongest(p), false)).toList(),
                        muscle ? muscleGenomes : genomes, Blueprint.ORIGINAL.forJoint(joint));
            }
        }
        for (JointKind joint : JointKind.values()) {
            if (joints.contains(joint.key())) {
                boolean muscle = joint == JointKind.MUSCLE;
                sweep(joint.key() + ", bounciest ground (restitution 1)", corners(joint).stream()
                        .map(p -> p.toBuilder().restitution(1).build()).toList(),
                        muscle ? muscleGenomes : genomes, Blueprint.ORIGINAL.forJoint(joint));
            }
        }
    }

    /**
     * Every body but the worm (swept above) x every joint kind, each joint of the body forced to
     * it ({@link BodyDefinition#withEveryDrive}), at every corner of the ranges with the
     * strongest joint and bristles on the bounciest ground at once: the hardest of the worm's
     * three sweeps in one, so that six bodies take minutes, not an hour.
     */
    private static void sweepBodies(List<String> joints, List<String> only) throws InputFileException {
        List<BodyDefinition> bodies = new ArrayList<>();
        for (String name : BodyFile.SHIPPED) {
            if (name.equals("worm")) {
                continue;
            }
            if (TestBodies.shipped(name)) {
                bodies.add(BodyFile.shipped(name));
            } else {
                System.out.printf("(shipped body %s is not in this build)%n", name);
            }
        }
        for (String name : TestBodies.NAMES) {
            bodies.add(BodyFile.read(TestBodies.path(name)));
        }
        Sensors sensors = RunConfig.defaults().blueprint().sensors();
        for (BodyDefinition body : bodies) {
            if (!only.isEmpty() && !only.contains(body.name())) {
                continue;
            }
            for (JointKind joint : JointKind.values()) {
                if (!joints.contains(joint.key())) {
                    continue;
                }
                Blueprint blueprint = Blueprint.builder().body(body.withEveryDrive(joint)).sensors(sensors)
                        .joint(joint).build();
                sweep(body.name() + " (" + body.partCount() + " parts), every joint " + joint.key()
                        + ", strongest joint and bristles, restitution 1", corners(joint).stream()
                        .map(p -> p.withSetae(Setae.MAX_RATIO).withJointStrength(strongest(p, body), false).toBuilder()
                                .restitution(1).build()).toList(), signGenomes(blueprint), blueprint);
            }
        }
    }

    /**
     * The 12 genomes of every weight ±1 for {@code blueprint}'s brain: all +1, all −1,
     * alternating both ways, rows, the diagonal, and six random sign patterns.
     */
    private static List<Genome> signGenomes(Blueprint blueprint) {
        int nodes = blueprint.brain().nodes();
        List<IntToDoubleFunction> patterns = List.of(i -> 1, i -> -1, i -> i % 2 == 0 ? 1 : -1,
                i -> i % 2 == 0 ? -1 : 1, i -> (i / nodes) % 2 == 0 ? 1 : -1, i -> i / nodes == i % nodes ? 1 : -1);
        List<Genome> genomes = new ArrayList<>();
        for (IntToDoubleFunction pattern : patterns) {
            double[] genes = new double[blueprint.genomeLength()];
            Arrays.setAll(genes, pattern::applyAsDouble);
            genomes.add(new Genome(genes));
        }
        SplittableRandom random = new SplittableRandom(1);
        for (int k = 0; k < 6; k++) {
            double[] signs = new double[blueprint.genomeLength()];
            for (int i = 0; i < signs.length; i++) {
                signs[i] = random.nextBoolean() ? 1 : -1;
            }
            genomes.add(new Genome(signs));
        }
        return genomes;
    }

    /**
     * The strongest joint strength a run of {@code body} may have at {@code physics}: for the
     * original's joint, the worm's strongest times the lightest part's mass in segments, if it
     * is lighter than one (RunConfig refuses more).
     */
    private static double strongest(PhysicsSettings physics, BodyDefinition body) {
        if (physics.joint() != JointKind.ORIGINAL) {
            return strongest(physics);
        }
        double lightest = 1;
        for (BodyDefinition.Joint joint : body.joints()) {
            lightest = Math.min(lightest, Math.min(body.part(joint.partA()).mass(), body.part(joint.partB()).mass()));
        }
        return PhysicsSettings.maxOriginalJointStrength(lightest);
    }

    /**
     * The strongest joint strength allowed at {@code physics}: the servo's torque cap and the
     * muscles' force cap are at their tops already.
     */
    private static double strongest(PhysicsSettings physics) {
        return physics.joint() == JointKind.SERVO || physics.joint() == JointKind.MUSCLE ? 1
                : PhysicsSettings.MAX_JOINT_STRENGTH;
    }

    /** Every combination of the extremes of each setting for {@code joint}, with the strongest servo and muscles. */
    private static List<PhysicsSettings> corners(JointKind joint) {
        List<PhysicsSettings> corners = new ArrayList<>();
        for (double scale : new double[] {PhysicsSettings.MIN_METRES_PER_PIXEL, PhysicsSettings.MAX_METRES_PER_PIXEL}) {
            for (double step : new double[] {PhysicsSettings.MIN_TIME_STEP, 1.0 / 60, PhysicsSettings.MAX_TIME_STEP}) {
                for (double gravity : new double[] {0, 1000}) {
                    for (int iterations : new int[] {1, 20}) {
                        for (double friction : new double[] {0, 10}) {
                            // Only the servo uses the gain.
                            for (double gain : joint == JointKind.SERVO ? new double[] {0.01, 1000} : new double[] {5}) {
                                corners.add(BASE.toBuilder().metresPerPixel(scale).timeStep(step)
                                        .iterations(iterations).gravity(gravity).friction(friction).joint(joint)
                                        .drive(Servo.GAIN, gain).drive(Servo.MAX_TORQUE, Servo.MAX_TORQUE.max())
                                        .drive(Muscle.STRENGTH, Muscle.STRENGTH.max()).build());
                            }
                        }
                    }
                }
            }
        }
        return corners;
    }

    private static void sweep(String name, List<PhysicsSettings> settings, List<Genome> genomes, Blueprint blueprint) {
        int failed = 0;
        double farthest = 0;
        for (PhysicsSettings physics : settings) {
            int failedHere = 0;
            for (Genome genome : genomes) {
                Score score = Trial.evaluate(genome, physics, blueprint, LIFESPAN);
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
        System.out.printf("%s: %d settings x %d genomes, %d broke; farthest sound life %.0f px (bound %.0f)%n",
                name, settings.size(), genomes.size(), failed, farthest, Trial.SANE_BOUND_PX);
    }
}
