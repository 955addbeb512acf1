package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.Fixture;
import org.jbox2d.dynamics.World;
import org.junit.jupiter.api.Test;

/** A terrain's profile from its points and generators, its placement of a body and the ground it builds. */
class TerrainTest {
    private static final PixelScale SCALE = new PixelScale(0.02);
    private static final Surface SURFACE = new Surface(0.2f, 0f, SCALE.length(0.01));

    private static Terrain.Feature feature(TerrainFeature kind, double... values) {
        return new Terrain.Feature(kind, java.util.Arrays.stream(values).boxed().toList());
    }

    @Test
    void flatGroundIsTheOriginalsTopEverywhere() {
        assertThat(Terrain.FLAT.isFlat()).isTrue();
        assertThat(Terrain.FLAT.groundYPx(-1000)).isEqualTo(190);
        assertThat(Terrain.FLAT.groundYPx(5000)).isEqualTo(190);
        assertThat(Terrain.FLAT.placed(BodyDefinition.WORM)).isSameAs(BodyDefinition.WORM);
    }

    @Test
    void pointsAreJoinedByStraightLinesAndLevelBeyondTheEnds() {
        Terrain ramp = Terrain.of("ramp", 1, List.of(new Terrain.Point(0, 190), new Terrain.Point(100, 150)),
                List.of());

        assertThat(ramp.groundYPx(-3000)).isEqualTo(190);
        assertThat(ramp.groundYPx(50)).isEqualTo(170);
        assertThat(ramp.groundYPx(9000)).isEqualTo(150);
    }

    @Test
    void aStepIsAVerticalFaceWhoseTopIsTheGroundThere() {
        Terrain steps = Terrain.of("steps", 1, List.of(), List.of(feature(TerrainFeature.STEPS_UP, 8, 100, 3, 0)));

        assertThat(steps.groundYPx(-1)).isEqualTo(190);
        assertThat(steps.groundYPx(0)).isEqualTo(182);
        assertThat(steps.groundYPx(150)).isEqualTo(174);
        assertThat(steps.groundYPx(250)).isEqualTo(166);
        assertThat(steps.groundYPx(5000)).isEqualTo(166);
        assertThat(steps.profileX(0)).isEqualTo(steps.profileX(1));
    }

    @Test
    void aGapIsAPitAndAHurdleAWall() {
        Terrain gap = Terrain.of("gap", 1, List.of(), List.of(feature(TerrainFeature.GAP, 20, 200, 100, 0, 1)));
        Terrain hurdle = Terrain.of("hurdle", 1, List.of(), List.of(feature(TerrainFeature.HURDLE, 6, 4, 100, 0, 1)));

        assertThat(gap.groundYPx(110)).isEqualTo(390);
        assertThat(gap.groundYPx(121)).isEqualTo(190);
        assertThat(hurdle.groundYPx(102)).isEqualTo(184);
        assertThat(hurdle.groundYPx(105)).isEqualTo(190);
    }

    @Test
    void hillsAreSmoothAndANewSeedDrawsNewOnesWhileStepsStay() {
        Terrain hills = Terrain.of("hills", 1, List.of(), List.of(feature(TerrainFeature.HILLS, 20, 400, 0, 4000)));
        Terrain other = hills.reseeded(2);
        Terrain steps = Terrain.of("steps", 1, List.of(), List.of(feature(TerrainFeature.STEPS_UP, 8, 100, 3, 0)));

        assertThat(hills.groundYPx(0)).isEqualTo(190);
        assertThat(hills.groundYPx(400)).isCloseTo(190, within(1e-9));
        double top = hills.groundYPx(200);
        assertThat(190 - top).isBetween(10.0, 20.0);
        assertThat(hills.groundYPx(201) - top).isLessThan(0.2);
        assertThat(other.groundYPx(200)).isNotEqualTo(top);
        assertThat(hills.isRandom()).isTrue();
        assertThat(steps.isRandom()).isFalse();
        assertThat(steps.reseeded(9).groundYPx(150)).isEqualTo(steps.groundYPx(150));
    }

    @Test
    void theSameLinesAndSeedGiveTheSameGround() {
        Terrain a = Terrain.of("r", 5, List.of(), List.of(feature(TerrainFeature.ROUGH, 4, 12, 0, 1000)));
        Terrain b = Terrain.of("r", 5, List.of(), List.of(feature(TerrainFeature.ROUGH, 4, 12, 0, 1000)));

        assertThat(a).isEqualTo(b);
        for (int i = 0; i < a.profilePoints(); i++) {
            assertThat(a.profileY(i)).isEqualTo(b.profileY(i));
        }
    }

    @Test
    void aBodyIsPlacedOnTheHighestGroundUnderIt() {
        Terrain raised = Terrain.of("raised", 1, List.of(new Terrain.Point(-400, 150), new Terrain.Point(0, 150)),
                List.of());
        BodyDefinition placed = raised.placed(BodyDefinition.WORM);

        for (int i = 0; i < placed.partCount(); i++) {
            assertThat(placed.part(i).yPx()).isEqualTo(BodyDefinition.WORM.part(i).yPx() - 40);
        }
        assertThat(placed.joint(0).yPx()).isEqualTo(BodyDefinition.WORM.joint(0).yPx() - 40);
    }

    @Test
    void theGroundIsBuiltOfPolygonsWithTheSurfacesSkin() {
        Terrain steps = Terrain.of("steps", 1, List.of(), List.of(feature(TerrainFeature.STEPS_UP, 8, 100, 3, 0)));
        World world = new World(new Vec2(0, -0.2f));

        steps.build(world, SCALE, SURFACE);

        Body ground = world.getBodyList();
        int fixtures = 0;
        for (Fixture f = ground.getFixtureList(); f != null; f = f.getNext()) {
            assertThat(f.getShape().m_radius).isEqualTo(SURFACE.skinMetres());
            assertThat(f.getFriction()).isEqualTo(0.2f);
            fixtures++;
        }
        // Left of the first step, the three treads, and from the last to the ground's end.
        assertThat(fixtures).isEqualTo(4);
    }

    @Test
    void aTerrainWithAProblemIsNotMade() {
        assertThatThrownBy(() -> Terrain.of("bad", 1, List.of(new Terrain.Point(10, 190), new Terrain.Point(5, 190)),
                List.of())).hasMessageContaining("x goes backwards");
    }
}
