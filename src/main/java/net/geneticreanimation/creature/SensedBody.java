package net.geneticreanimation.creature;

/**
 * What sensors can read off a body at one instant, in the original's coordinates: centres in
 * pixels (y down), angles in the original's sense (clockwise on screen is positive), ground
 * contact, and which parts each joint joins. {@link Animal} is one, read live from its world; a
 * test can pose one by hand. The joins default to a worm's: joint j between parts j and j + 1,
 * the front part tracked and the heading from part 0 to it.
 */
public interface SensedBody {
    int parts();

    /** x of part i's centre, original pixels. */
    double xPx(int i);

    /** y of part i's centre, original pixels, growing downwards. */
    double yPx(int i);

    /** Part i's rotation, radians, in the original's sense. */
    double angle(int i);

    /** Whether part i touches the ground (or the wall: anything that does not move). */
    boolean touchesGround(int i);

    /** The ground's y at x, original pixels (y down): the original's level ground unless the world has a terrain. */
    default double groundYPx(double xPx) {
        return PixelScale.GROUND_TOP_PX;
    }

    /** How far part i reaches below its centre, original pixels: its lowest corner's depth; 0 for a body posed as points. */
    default double depthBelowCentrePx(int i) {
        return 0;
    }

    /** How many joints the body has. */
    /** Where the task's target is, px along x, or NaN if the task has none. */
    default double targetXPx() {
        return Double.NaN;
    }

    default int joints() {
        return parts() - 1;
    }

    /** The part joint j turns relative to. */
    default int jointPartA(int joint) {
        return joint;
    }

    /** The other part of joint j. */
    default int jointPartB(int joint) {
        return joint + 1;
    }

    /** The part whose travel is the fitness. */
    default int tracked() {
        return parts() - 1;
    }

    /** The part the heading points from towards the tracked one, or −1 for the tracked part's own axis. */
    default int headingRear() {
        return 0;
    }
}
