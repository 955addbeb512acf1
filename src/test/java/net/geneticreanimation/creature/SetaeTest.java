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

/** The bristles on a real segment on real ground: sliding tail-wards meets {@code ratio} times the friction. */
class SetaeTest {
    private static final float FRICTION = 0.1f;

    /** How far a segment sent sliding at {@code speed} m/s along its axis (+x: towards its head) goes in two seconds, m. */
    private static float slide(Setae setae, float speed, float angle) {
        World world = new World(new Vec2(0, -10));
        setae.grow(world);
        Surface surface = new Surface(FRICTION, 0, 0.01f);
        PolygonShape ground = new PolygonShape();
        ground.setAsBox(50, 1);
        BodyDef groundDef = new BodyDef();
        groundDef.position.set(0, -1);
        world.createBody(groundDef).createFixture(surface.fixture(ground));
        BodyDef def = new BodyDef();
        def.type = BodyType.DYNAMIC;
        def.position.set(0, 0.1f + 0.02f);
        def.angle = angle;
        def.fixedRotation = true;
        Body segment = world.createBody(def);
        PolygonShape box = new PolygonShape();
        box.setAsBox(0.2f, 0.1f);
        FixtureDef fixture = surface.fixture(box);
        fixture.density = 1;
        segment.createFixture(fixture);
        Vec2 along = new Vec2((float) Math.cos(angle), (float) Math.sin(angle));
        segment.setLinearVelocity(along.mul(speed));
        for (int step = 0; step < 120; step++) {
            world.step(1f / 60, 8, 3);
        }
        return Vec2.dot(segment.getPosition(), along);
    }

    @Test
    void withoutBristlesASlideGoesAsFarEitherWay() {
        assertThat(slide(Setae.NONE, 1, 0)).isCloseTo(-slide(Setae.NONE, -1, 0), within(1e-3f));
    }

    @Test
    void slidingTailwardsMeetsTheRatioTimesTheFriction() {
        Setae setae = new Setae(4);

        float headwards = slide(setae, 1, 0);
        float tailwards = -slide(setae, -1, 0);

        // v² / (2 μ g): 0.5 m at friction 0.1, and a quarter of it at four times the friction.
        assertThat(headwards).isCloseTo(slide(Setae.NONE, 1, 0), within(1e-3f)).isCloseTo(0.5f, within(0.05f));
        assertThat(tailwards).isCloseTo(headwards / 4, within(0.03f));
    }

    @Test
    void theSegmentsOwnAxisDecidesNotTheWorlds() {
        Setae setae = new Setae(4);
        // Turned half round, the segment's head points to -x: sliding to +x along its own axis is now tail-wards.
        float turned = (float) Math.PI;

        // Within the float rounding of a half turn; the difference that matters is the factor 4.
        assertThat(slide(setae, 1, turned)).isCloseTo(slide(setae, 1, 0), within(0.005f));
        assertThat(-slide(setae, -1, turned)).isCloseTo(-slide(setae, -1, 0), within(0.005f));
    }

    @Test
    void aRatioOfOneInstallsNothingAndARatioOutsideTheRangeIsRefused() {
        World world = new World(new Vec2(0, -10));
        Setae.NONE.grow(world);
        assertThat(world.getContactManager().m_contactListener).isNull();
        new Setae(2).grow(world);
        assertThat(world.getContactManager().m_contactListener).isNotNull();

        assertThatThrownBy(() -> new Setae(Setae.MAX_RATIO * 2)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("setae must be in [0.01, 100.0], was 200.0");
        assertThatThrownBy(() -> new Setae(0)).isInstanceOf(IllegalArgumentException.class);
    }
}
