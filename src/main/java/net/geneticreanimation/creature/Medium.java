package net.geneticreanimation.creature;

import java.util.List;
import net.geneticreanimation.base.Keyed;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;

/**
 * What the animal moves through, by the name the {@code medium} setting uses. In water each face
 * of each part that moves into the water meets a viscous drag against its velocity along its
 * normal, drag × speed × face length, at the face's centre (Sims 1994's model), and the body is
 * as heavy as the water it displaces, so gravity is off. Immutable and thread-safe.
 */
public enum Medium implements Keyed {
    AIR("air", "no drag, gravity as set"),
    WATER("water", "a viscous drag on every face, no gravity");

    /** The most drag the fixed step integrates stably on the lightest shipped part, kg/(px s). */
    public static final double MAX_DRAG = 1;
    public static final List<Medium> ALL = List.of(values());

    private final String key;
    private final String description;

    Medium(String key, String description) {
        this.key = key;
        this.description = description;
    }

    @Override
    public String key() {
        return key;
    }

    public String description() {
        return description;
    }

    /** The gravity this medium leaves of {@code gravity}, px/s². */
    public double gravity(double gravity) {
        return this == WATER ? 0 : gravity;
    }

    /** Every kind as "key (what it is)": for help texts. */
    public static String described() {
        return Keyed.described(ALL, Medium::description, " or ");
    }

    /**
     * The water's push on the parts of an animal, one step's forces at a time. Not thread-safe:
     * it lives with one animal; nothing is allocated per step.
     */
    static final class Drag {
        private static final float[][] NORMALS = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
        /** Drag in jbox2d's units, N s / m²: drag px-units over metres per pixel. */
        private final float coefficient;
        private final Vec2 localPoint = new Vec2();
        private final Vec2 localNormal = new Vec2();
        private final Vec2 point = new Vec2();
        private final Vec2 normal = new Vec2();
        private final Vec2 velocity = new Vec2();
        private final Vec2 force = new Vec2();

        Drag(double dragPx, PixelScale scale) {
            this.coefficient = (float) (dragPx / scale.metresPerPixel());
        }

        /** Applies the drag on each face of {@code part}, a box of these half extents in metres. */
        void push(Body part, float halfWidth, float halfHeight) {
            for (float[] n : NORMALS) {
                float half = n[0] == 0 ? halfHeight : halfWidth;
                float faceLength = 2 * (n[0] == 0 ? halfWidth : halfHeight);
                localNormal.set(n[0], n[1]);
                localPoint.set(n[0] * half, n[1] * half);
                part.getWorldPointToOut(localPoint, point);
                part.getWorldVectorToOut(localNormal, normal);
                part.getLinearVelocityFromWorldPointToOut(point, velocity);
                float into = Vec2.dot(velocity, normal);
                if (into > 0) {
                    float push = -coefficient * into * faceLength;
                    force.set(normal.x * push, normal.y * push);
                    part.applyForce(force, point);
                }
            }
        }
    }
}
