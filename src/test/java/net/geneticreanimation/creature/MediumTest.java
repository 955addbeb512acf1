package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.World;
import org.junit.jupiter.api.Test;

/** Air and water: water takes gravity away and drags every face that moves into it, on a real box. */
class MediumTest {
    private static final PixelScale SCALE = new PixelScale(0.02);

    /** A 20 x 10 px box of 1 kg moving at {@code velocity} m/s in a world without gravity. */
    private static Body box(World world, Vec2 velocity) {
        BodyDef def = new BodyDef();
        def.type = BodyType.DYNAMIC;
        Body box = world.createBody(def);
        PolygonShape shape = new PolygonShape();
        shape.setAsBox(SCALE.length(10), SCALE.length(5));
        box.createFixture(shape, 1f / (SCALE.length(20) * SCALE.length(10)));
        box.setLinearVelocity(velocity);
        return box;
    }

    /** The box's speed after {@code steps} steps with the drag {@code dragPx} pushing it each step. */
    private static Body dragged(double dragPx, Vec2 velocity, int steps) {
        World world = new World(new Vec2(0, 0));
        Body box = box(world, velocity);
        Medium.Drag drag = new Medium.Drag(dragPx, SCALE);
        for (int i = 0; i < steps; i++) {
            drag.push(box, SCALE.length(10), SCALE.length(5));
            world.step(1f / 60, 8, 3);
        }
        return box;
    }

    @Test
    void waterTakesGravityAwayAndAirLeavesIt() {
        assertThat(Medium.WATER.gravity(500)).isZero();
        assertThat(Medium.AIR.gravity(500)).isEqualTo(500);
        assertThat(Medium.described()).isEqualTo("air (no drag, gravity as set) or water (a viscous drag on every face,"
                + " no gravity)");
    }

    @Test
    void theDragSlowsABoxAsAViscousForceWithoutTurningIt() {
        Body still = dragged(0.5, new Vec2(0, 0), 30);
        Body moving = dragged(0.5, new Vec2(1, 0), 1);

        assertThat(still.getLinearVelocity().length()).isZero();
        // One step of drag × speed × face length on the leading face (10 px), over 1 kg: dv = F dt.
        float expected = (float) (1 - 0.5 / SCALE.metresPerPixel() * 1 * SCALE.length(10) / 60);
        assertThat(moving.getLinearVelocity().x).isCloseTo(expected, within(1e-4f));
        assertThat(moving.getAngularVelocity()).as("the push is at the face's centre").isCloseTo(0, within(1e-6f));
    }

    @Test
    void theLongFacesMeetMoreDragThanTheShortOnes() {
        Body sideways = dragged(0.5, new Vec2(1, 0), 20);
        Body upwards = dragged(0.5, new Vec2(0, 1), 20);

        // Moving up, the 20 px top face leads; moving along, the 10 px front face does.
        assertThat(upwards.getLinearVelocity().y).isLessThan(sideways.getLinearVelocity().x).isPositive();
    }
}
