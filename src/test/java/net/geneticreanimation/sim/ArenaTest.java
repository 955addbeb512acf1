package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.Animal;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.PixelScale;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.junit.jupiter.api.Test;

/** The world of one life: the original's long flat ground and its wall, gravity as set, one animal. */
class ArenaTest {
    private static List<Body> staticBodies(Arena arena) {
        List<Body> found = new ArrayList<>();
        for (Body body = arena.world().getBodyList(); body != null; body = body.getNext()) {
            if (body.getType() == BodyType.STATIC) {
                found.add(body);
            }
        }
        return found;
    }

    @Test
    void theFlatArenaIsTheGroundAndTheWallWhereTheOriginalHadThem() {
        Arena arena = new Arena(SimulationFixtures.PHYSICS);
        PixelScale scale = arena.settings().scale();

        List<Body> fixed = staticBodies(arena);
        assertThat(fixed).hasSize(2);
        List<Double> xs = fixed.stream().map(b -> scale.xPx(b.getPosition().x)).sorted().toList();
        assertThat(xs.get(0)).isCloseTo(Arena.WALL_X_PX, within(0.01));
        assertThat(xs.get(1)).isCloseTo(Arena.GROUND_LEFT_PX + Arena.GROUND_LENGTH_PX / 2, within(0.5));
        assertThat(arena.world().getGravity().y)
                .isCloseTo(-scale.acceleration(SimulationFixtures.PHYSICS.gravity()), within(1e-6f));
    }

    @Test
    void aWormDropsOntoTheGroundsTopAndRestsThere() {
        Arena arena = new Arena(SimulationFixtures.PHYSICS);
        Animal worm = arena.addAnimal(Blueprint.ORIGINAL);
        double startY = worm.yPx(0);

        for (int step = 0; step < 240; step++) {
            arena.step();
        }

        for (int i = 0; i < worm.parts(); i++) {
            // y grows downwards: a segment lying flat has its centre half its height above the ground's top;
            // one tilted against its neighbour rests higher, but never half its length up, nor sunk in.
            assertThat(worm.yPx(i)).as("part %d", i).isGreaterThan(startY)
                    .isBetween(PixelScale.GROUND_TOP_PX - BodyDefinition.SEGMENT_WIDTH_PX / 2,
                            PixelScale.GROUND_TOP_PX - BodyDefinition.SEGMENT_HEIGHT_PX / 2 + 0.5);
            assertThat(worm.touchesGround(i)).as("part %d", i).isTrue();
        }
        assertThat(arena.animal()).isSameAs(worm);
    }

    @Test
    void anArenaHoldsOneAnimal() {
        Arena arena = new Arena(SimulationFixtures.PHYSICS);
        assertThat(arena.animal()).isNull();
        arena.addAnimal(Blueprint.ORIGINAL);

        assertThatThrownBy(() -> arena.addAnimal(Blueprint.ORIGINAL)).isInstanceOf(IllegalStateException.class)
                .hasMessage("the arena already holds an animal");
    }
}
