package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;
import org.junit.jupiter.api.Test;

/** What a surface is made of, on a real box on real ground: its friction stops a slide, its restitution bounces. */
class SurfaceTest {
    private static final float SKIN = 0.01f;

    /** A 0.4 m box of {@code surface} at height {@code y} above ground of the same surface, moving at {@code velocity}. */
    private static Body boxOnGround(World world, Surface surface, float y, Vec2 velocity) {
        PolygonShape ground = new PolygonShape();
        ground.setAsBox(50, 1);
        BodyDef groundDef = new BodyDef();
        groundDef.position.set(0, -1);
        world.createBody(groundDef).createFixture(surface.fixture(ground));
        BodyDef def = new BodyDef();
        def.type = BodyType.DYNAMIC;
        def.position.set(0, y);
        Body box = world.createBody(def);
        PolygonShape shape = new PolygonShape();
        shape.setAsBox(0.2f, 0.2f);
        FixtureDef fixture = surface.fixture(shape);
        fixture.density = 1;
        box.createFixture(fixture);
        box.setLinearVelocity(velocity);
        return box;
    }

    @Test
    void aFixtureCarriesTheSurfaceAndSetsTheSkinOnItsBox() {
        PolygonShape box = new PolygonShape();
        box.setAsBox(1, 1);

        FixtureDef fixture = new Surface(0.7f, 0.25f, 0.003f).fixture(box);

        assertThat(fixture.shape).isSameAs(box);
        assertThat(box.m_radius).isEqualTo(0.003f);
        assertThat(fixture.friction).isEqualTo(0.7f);
        assertThat(fixture.restitution).isEqualTo(0.25f);
    }

    @Test
    void aSurfaceOutsideItsRangesIsRefused() {
        assertThatThrownBy(() -> new Surface(-0.1f, 0, SKIN)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("friction");
        assertThatThrownBy(() -> new Surface(Float.POSITIVE_INFINITY, 0, SKIN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Surface(0.5f, 1.5f, SKIN)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("restitution");
        assertThatThrownBy(() -> new Surface(0.5f, -0.1f, SKIN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Surface(0.5f, Float.NaN, SKIN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Surface(0.5f, 0, 0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("skin");
        assertThat(new Surface(0, 1, SKIN).restitution()).isEqualTo(1);
    }

    /** The fastest the box rises after falling 1 m onto the ground, m/s. */
    private static float bounce(float restitution) {
        World world = new World(new Vec2(0, -10));
        Body box = boxOnGround(world, new Surface(0.5f, restitution, SKIN), 1, new Vec2(0, 0));
        float fastestUp = 0;
        for (int step = 0; step < 120; step++) {
            world.step(1f / 60, 8, 3);
            fastestUp = Math.max(fastestUp, box.getLinearVelocity().y);
        }
        return fastestUp;
    }

    @Test
    void restitutionIsTheShareOfTheFallingSpeedKeptInTheBounce() {
        // Falling 0.8 m (to the skin) under 10 m/s² hits at 4 m/s.
        float impact = (float) Math.sqrt(2 * 10 * 0.8);

        assertThat(bounce(0)).isLessThan(0.05f);
        assertThat(bounce(0.5f)).isCloseTo(0.5f * impact, within(0.15f * impact));
        assertThat(bounce(0.9f)).isGreaterThan(bounce(0.5f));
    }

    /** How far the box slides at 2 m/s across the ground in two seconds, m. */
    private static float slide(float friction) {
        World world = new World(new Vec2(0, -10));
        Body box = boxOnGround(world, new Surface(friction, 0, SKIN), 0.2f + 2 * SKIN, new Vec2(2, 0));
        for (int step = 0; step < 120; step++) {
            world.step(1f / 60, 8, 3);
        }
        return box.getPosition().x;
    }

    @Test
    void frictionStopsASlide() {
        assertThat(slide(0)).isCloseTo(4, within(0.05f));
        // Friction 0.5 under 10 m/s² stops 2 m/s in 0.4 s, after 2² / (2 · 5) = 0.4 m.
        assertThat(slide(0.5f)).isCloseTo(0.4f, within(0.05f));
    }
}
