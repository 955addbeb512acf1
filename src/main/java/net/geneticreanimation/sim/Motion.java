package net.geneticreanimation.sim;

import java.util.Optional;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;

/**
 * How one animal moved in a whole life, as {@code replay --all} reports it and the comparison with
 * the 2009 program uses it: the fitness, the {@link Gait} of the whole life, and its airborne
 * share and highest jump once more after the start's first {@link Gait#SETTLING_STEPS} steps (the
 * worm starts 15 px above the ground and drops). Immutable.
 *
 * @param fitness               the score's fitness, px (the failure score if it failed)
 * @param failed                whether the simulation broke
 * @param gait                  {@link Gait#name()}, or "failed"
 * @param turns                 net turns of the turning part (a worm's middle segment)
 * @param airborneShare         share of steps with the whole body off the ground
 * @param highestJumpPx         the largest clearance, px
 * @param settledAirborneShare  the same after step {@link Gait#SETTLING_STEPS}
 * @param settledHighestJumpPx  the same after step {@link Gait#SETTLING_STEPS}, px
 * @param settledLargestBend    the largest bend of any gap after step {@link Gait#SETTLING_STEPS}, rad
 * @param settledFoldedShare    share of joint-steps after it bent past {@link Gait#FOLDED_BEND}
 * @param legs                  how its feet moved, when its body has {@link Gait#feet} (so that it could walk or hop)
 * @param workPx                the mechanical work its drives did, kg·px²/s² ({@link Trial#workPx})
 */
public record Motion(double fitness, boolean failed, String gait, double turns, double airborneShare,
                     double highestJumpPx, double settledAirborneShare, double settledHighestJumpPx,
                     double settledLargestBend, double settledFoldedShare, Optional<Legs> legs,
                     double workPx) {
    public static final String FAILED = "failed";

    /** A motion whose work was not measured (NaN). */
    public Motion(double fitness, boolean failed, String gait, double turns, double airborneShare,
                  double highestJumpPx, double settledAirborneShare, double settledHighestJumpPx,
                  double settledLargestBend, double settledFoldedShare, Optional<Legs> legs) {
        this(fitness, failed, gait, turns, airborneShare, highestJumpPx, settledAirborneShare, settledHighestJumpPx,
                settledLargestBend, settledFoldedShare, legs, Double.NaN);
    }

    /**
     * How a legged body's feet and torso moved after step {@link Gait#SETTLING_STEPS}: the
     * measures of walking and hopping. Immutable.
     *
     * @param torsoUpShare     {@link Gait#settledTorsoUpShare()}
     * @param steppingFeet     how many of its feet {@linkplain Gait#steppingFeet() stepped}
     * @param feet             how many feet it has
     * @param alternatingShare {@link Gait#settledAlternatingShare()}
     * @param takeOffs         {@link Gait#settledTakeOffs()}
     */
    public record Legs(double torsoUpShare, int steppingFeet, int feet, double alternatingShare, int takeOffs) {
        static Optional<Legs> of(Gait gait) {
            if (!gait.legged()) {
                return Optional.empty();
            }
            boolean[] stepping = gait.steppingFeet();
            int count = 0;
            for (boolean foot : stepping) {
                count += foot ? 1 : 0;
            }
            return Optional.of(new Legs(gait.settledTorsoUpShare(), count, stepping.length,
                    gait.settledAlternatingShare(), gait.settledTakeOffs()));
        }
    }

    /** Simulates {@code genome} for {@code lifespan} steps and sums up how it moved. */
    public static Motion of(Genome genome, PhysicsSettings physics, Blueprint blueprint, int lifespan) {
        return of(genome, physics, blueprint, lifespan, java.util.List.of(), new double[0]);
    }

    /**
     * As {@link #of(Genome, PhysicsSettings, Blueprint, int)}, also putting the values of {@code
     * descriptors} (as an evaluation that describes its lives gives them) into {@code values}.
     */
    public static Motion of(Genome genome, PhysicsSettings physics, Blueprint blueprint, int lifespan,
                            java.util.List<Descriptor> descriptors, double[] values) {
        Trial trial = new Trial(genome, physics, blueprint);
        Gait gait = new Gait(trial.blueprint().body(), blueprint.body(), physics.joint(), physics.habitat().terrain());
        while (trial.steps() < lifespan && trial.advance(1) == 1) {
            gait.observe(trial.pose());
        }
        System.arraycopy(Descriptor.values(descriptors, gait), 0, values, 0, descriptors.size());
        Score score = trial.score();
        return new Motion(score.fitness(), score.failed(), score.failed() ? FAILED : gait.name(), gait.turns(),
                gait.airborneShare(), gait.highestJumpPx(), gait.settledAirborneShare(), gait.settledHighestJumpPx(),
                gait.settledLargestBend(), gait.settledFoldedShare(), Legs.of(gait), trial.workPx());
    }

    /** Whether its body has feet. */
    public boolean legged() {
        return legs.isPresent();
    }

    /** Whether it turned over at least once, either way. */
    public boolean rolls() {
        return !failed && Math.abs(turns) >= Gait.ROLLING_TURNS;
    }
}
