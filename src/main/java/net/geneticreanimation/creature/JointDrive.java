package net.geneticreanimation.creature;

import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.World;

/**
 * How the gap between two parts is joined, how many brain outputs drive it,
 * what each output asks for and how fast the command may follow. A drive is an immutable description; {@link #join} builds one gap's
 * joint into a world and returns the {@link DrivenJoint} that the animal commands once per step,
 * after the brain has acted and before the next physics step.
 *
 * <p>Angles here are jbox2d's (counter-clockwise positive, the mirror of the original's);
 * lengths are metres. A kind of joint is a drive plus its {@link JointKind} entry, which
 * names it, lists the parameters the drive declares and builds it.
 */
public interface JointDrive {
    /**
     * The original's spring constant, in its units kg·px²/s² per radian (a torque per radian of
     * error): scale it with {@link PixelScale#torque}.
     */
    double ORIGINAL_SPRING_CONSTANT = 500;

    /**
     * Joins the joint's {@code partA} to its {@code partB} across {@code gap} in {@code world}.
     */
    DrivenJoint join(World world, Body partA, Body partB, Gap gap, PixelScale scale);

    /** Brain outputs per gap, each with its own command: 1, a rest angle; the muscles have 2. */
    default int outputsPerGap() {
        return 1;
    }

    /** Every command at the start, before the brain has acted: a straight gap's rest angle, 0. */
    default double initialCommand() {
        return 0;
    }

    /**
     * The command an output of node value {@code node} (in [-1, 1]) asks for: the original's
     * target angle node · π, mirrored into jbox2d's sense.
     */
    default double target(double node) {
        return PixelScale.mirrorAngle(node * Math.PI);
    }

    /**
     * The command after one step from {@code command} towards {@code target}: the original's
     * effector, at most π/10 per step.
     */
    default double nextCommand(double command, double target) {
        return Effector.ORIGINAL.next(command, target);
    }

    /** Builds a kind's drive: see {@link JointKind#drive}. */
    @FunctionalInterface
    interface Factory {
        JointDrive create(DriveSettings settings, double strength, double timeStep);
    }
}
