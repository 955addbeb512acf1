package net.geneticreanimation.creature;

import net.geneticreanimation.base.Parameter;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.dynamics.FixtureDef;

/**
 * What a box's surface is made of: its friction, its restitution, and the skin jbox2d keeps around it. jbox2d
 * treats every polygon as rounded by its radius (the skin): two boxes touch when their skins
 * meet, so resting boxes stay up to two skins apart. The skin is part of the model: with
 * jbox2d's own, two touching worm segments cannot fold flat against each other (see
 * docs/model.md, "The skin"). Immutable and thread-safe.
 *
 * @param friction    friction coefficient
 * @param restitution bounciness: the share of the speed along the contact's normal kept in a bounce, in [0, 1]
 * @param skinMetres  the polygon radius jbox2d keeps around the box, metres
 */
public record Surface(float friction, float restitution, float skinMetres) {
    public static final double MAX_FRICTION = 10;
    public static final Parameter FRICTION = Parameter.decimal("friction", 0, MAX_FRICTION, "0.2", "MU",
            "Friction of parts and ground (the original engine's default, 0.2).");
    public static final Parameter RESTITUTION = Parameter.decimal("restitution", 0, 1, "0", "E",
            "Bounciness of parts and ground: the share of its speed a box keeps bouncing off (the original "
            + "engine's 0: no bounce; 1: a perfect bounce).");

    public Surface {
        FRICTION.check(friction);
        RESTITUTION.check(restitution);
        if (!(skinMetres > 0f) || !Float.isFinite(skinMetres)) {
            throw new IllegalArgumentException("skin must be positive and finite, was " + skinMetres);
        }
    }

    /** A fixture of {@code box} with this surface, its skin set on the box. */
    public FixtureDef fixture(PolygonShape box) {
        box.m_radius = skinMetres;
        FixtureDef fixture = new FixtureDef();
        fixture.shape = box;
        fixture.friction = friction;
        fixture.restitution = restitution;
        return fixture;
    }
}
