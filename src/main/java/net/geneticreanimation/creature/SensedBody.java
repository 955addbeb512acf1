package net.geneticreanimation.creature;

/**
 * What sensors can read off a body at one instant, in the original's coordinates: centres in
 * pixels (y down), angles in the original's sense (clockwise on screen is positive), and ground
 * contact. {@link Worm} is one, read live from its world; a test can pose one by hand.
 */
public interface SensedBody {
    int segments();

    /** x of segment i's centre, original pixels. */
    double xPx(int i);

    /** y of segment i's centre, original pixels, growing downwards. */
    double yPx(int i);

    /** Segment i's rotation, radians, in the original's sense. */
    double angle(int i);

    /** Whether segment i touches the ground (or the wall: anything that does not move). */
    boolean touchesGround(int i);
}
