package net.geneticreanimation.creature;

import net.geneticreanimation.brain.Brain;

/**
 * A body in a jbox2d world that a {@link Brain} drives: it senses, acts once per physics step,
 * and reports where it is. {@link Animal} is the original's creature; how long its genome is
 * follows from its {@link Blueprint}. As a {@link SensedBody} it can be read part by part
 * without copying: a viewer that keeps every step of a life reads it so.
 */
public interface Creature extends SensedBody {
    /** Senses, thinks, and sets the motors for the next physics step. */
    void act(Brain brain);

    /** x of the tracked part, whose displacement is the fitness, in original pixels. */
    double trackedXPx();

    /**
     * The mechanical work its drives have done so far, in the original's units kg·px²/s²: each
     * joint's {@link DrivenJoint#workJoules}, summed. Measuring it changes nothing.
     */
    default double workPx() {
        return 0;
    }

    /** Shows the creature where its task's target is now, px along x (NaN: no target), for the {@code target} input. */
    default void aimAt(double targetXPx) {
    }

    /**
     * Whether the simulation of this creature is still sound: every position and velocity
     * finite, every body within {@code boundPx} original pixels of the origin on each axis and
     * slower than {@code speedBoundPx} original pixels per second on each axis.
     */
    boolean isSound(double boundPx, double speedBoundPx);

    /** Where every part is now, in original pixels and angles: a copy. */
    default Pose pose() {
        int count = parts();
        double[] x = new double[count];
        double[] y = new double[count];
        double[] a = new double[count];
        boolean[] touching = new boolean[count];
        for (int i = 0; i < count; i++) {
            x[i] = xPx(i);
            y[i] = yPx(i);
            a[i] = angle(i);
            touching[i] = touchesGround(i);
        }
        return new Pose(x, y, a, touching);
    }
}
