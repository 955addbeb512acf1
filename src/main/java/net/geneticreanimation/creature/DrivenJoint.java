package net.geneticreanimation.creature;

/**
 * One gap's joint, built by a {@link JointDrive}. Not thread-safe: it belongs to one world.
 */
public interface DrivenJoint {
    /**
     * Commands the joint for the next physics step from its commands, {@code commands[first]}
     * up to {@code commands[first + outputsPerGap - 1]} (see {@link JointDrive#outputsPerGap}):
     * a rest angle in jbox2d's sense relative to part A, or the muscles' rest
     * lengths. Called once per step; allocates nothing.
     */
    void drive(double[] commands, int first);

    /**
     * The mechanical work this joint's drive has done so far, joules (N·m), counted as the
     * absolute value of each step's: each kind's own power (see docs/model.md). Reading it
     * changes nothing in the world.
     */
    default double workJoules() {
        return 0;
    }
}
