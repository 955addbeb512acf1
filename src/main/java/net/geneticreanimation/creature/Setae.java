package net.geneticreanimation.creature;

import net.geneticreanimation.base.Parameter;
import org.jbox2d.callbacks.ContactImpulse;
import org.jbox2d.callbacks.ContactListener;
import org.jbox2d.collision.Manifold;
import org.jbox2d.collision.WorldManifold;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.World;
import org.jbox2d.dynamics.contacts.Contact;

/**
 * The bristles (setae) on every part: short rear-pointing hairs that let a part slide towards
 * its head more easily than towards its tail, as an earthworm's segments do. {@code ratio} is
 * the friction a part meets sliding towards its tail over the friction sliding towards its head,
 * along the part's own axis; 1 is the original's ground, the same friction every way. A part's
 * head end is its own +x end (the worm's head is its rightmost segment).
 *
 * <p>Applied per contact of a part with anything that does not move (ground, wall), in
 * jbox2d's pre-solve, before each step's solver: the contact's friction is the surfaces' own,
 * times {@code ratio} while the part's velocity at the contact, along its axis, points
 * towards its tail. Immutable; {@link #grow} installs them into one world.
 *
 * @param ratio friction sliding tail-wards over friction sliding head-wards
 */
public record Setae(double ratio) {
    public static final double MIN_RATIO = 0.01;
    public static final double MAX_RATIO = 100;
    public static final Parameter SETAE = Parameter.decimal("setae", MIN_RATIO, MAX_RATIO, "1", "RATIO",
            "Bristles on every part: the friction a part meets sliding towards its tail over the friction sliding "
            + "towards its head, along its own axis (1: the original's ground, the same every way; 10: an "
            + "earthworm's rear-pointing setae).");
    /** No bristles: the original's ground, the same friction every way. */
    public static final Setae NONE = new Setae(1);

    public Setae {
        SETAE.check(ratio);
    }

    /**
     * Installs the bristles into {@code world} as its contact listener; with a ratio of 1 it
     * installs nothing, so that an animal without bristles is simulated exactly as before they
     * existed. A world has one listener: nothing else may set one.
     */
    public void grow(World world) {
        if (ratio != 1) {
            world.setContactListener(new Bristles((float) ratio));
        }
    }

    /** The listener of one world. Not thread-safe: its world's thread calls it. Allocates nothing per call. */
    private static final class Bristles implements ContactListener {
        private final Vec2 head = new Vec2(1, 0);
        private final float ratio;
        private final WorldManifold manifold = new WorldManifold();
        private final Vec2 axis = new Vec2();
        private final Vec2 velocity = new Vec2();

        Bristles(float ratio) {
            this.ratio = ratio;
        }

        @Override
        public void preSolve(Contact contact, Manifold oldManifold) {
            Body a = contact.getFixtureA().getBody();
            Body b = contact.getFixtureB().getBody();
            Body part;
            if (a.getType() == BodyType.DYNAMIC && b.getType() == BodyType.STATIC) {
                part = a;
            } else if (b.getType() == BodyType.DYNAMIC && a.getType() == BodyType.STATIC) {
                part = b;
            } else {
                return;
            }
            contact.resetFriction();
            int points = contact.getManifold().pointCount;
            if (points == 0) {
                return;
            }
            contact.getWorldManifold(manifold);
            part.getWorldVectorToOut(head, axis);
            float along = 0;
            for (int i = 0; i < points; i++) {
                part.getLinearVelocityFromWorldPointToOut(manifold.points[i], velocity);
                along += Vec2.dot(velocity, axis);
            }
            if (along < 0) {
                contact.setFriction(contact.getFriction() * ratio);
            }
        }

        @Override
        public void beginContact(Contact contact) {
        }

        @Override
        public void endContact(Contact contact) {
        }

        @Override
        public void postSolve(Contact contact, ContactImpulse impulse) {
        }
    }
}
