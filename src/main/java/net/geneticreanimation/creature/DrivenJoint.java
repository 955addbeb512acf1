package net.geneticreanimation.creature;

/**
 * One gap's joint, built by a {@link JointDrive}. Not thread-safe: it belongs to one world.
 */
public interface DrivenJoint {
    /**
     * Commands the joint for the next physics step towards {@code restAngle} (jbox2d's sense,
     * relative to the left segment). Called once per step; allocates nothing.
     */
    void drive(double restAngle);
}
