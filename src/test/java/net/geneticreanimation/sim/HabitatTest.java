package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import net.geneticreanimation.creature.Animal;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.Medium;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.TerrainFeature;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Score;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.junit.jupiter.api.Test;

/** The world's terrain and water, in real jbox2d worlds. */
class HabitatTest {
    private static final PhysicsSettings AIR = SimulationFixtures.PHYSICS;
    private static final Terrain RAISED = Terrain.of("raised", 1, java.util.List.of(new Terrain.Point(-400, 140),
            new Terrain.Point(100, 140)), java.util.List.of());

    private static Genome genome(long seed) {
        return Genome.random(Blueprint.ORIGINAL.genomeLength(), new SplittableRandom(seed));
    }

    @Test
    void anAnimalRestsOnRaisedGroundAsOnTheOriginals() {
        Trial flat = new Trial(genome(3), AIR, Blueprint.ORIGINAL);
        Trial raised = new Trial(genome(3), AIR.toBuilder().terrain(RAISED).build(), Blueprint.ORIGINAL);
        // Early in the drop onto the ground, before the two lives part ways.
        flat.advance(10);
        raised.advance(10);

        for (int i = 0; i < 5; i++) {
            assertThat(raised.pose().yPx()[i]).isCloseTo(flat.pose().yPx()[i] - 50, org.assertj.core.api.Assertions
                    .within(0.01));
        }
    }

    @Test
    void aWormOnASlopeStandsOnItNotInIt() {
        Terrain slope = Terrain.of("slope", 1, java.util.List.of(), java.util.List.of(new Terrain.Feature(
                TerrainFeature.SLOPE, java.util.List.of(0.3, -200.0, 5000.0))));
        Trial trial = new Trial(genome(11), AIR.toBuilder().terrain(slope).build(), Blueprint.ORIGINAL);
        for (int step = 0; step < 600; step++) {
            trial.advance(1);
            for (int i = 0; i < 5; i++) {
                double x = trial.pose().xPx()[i];
                // A segment's centre is never deeper than its half diagonal into the ground under it.
                assertThat(trial.pose().yPx()[i]).isLessThan(slope.groundYPx(x) + 1);
            }
        }
    }

    @Test
    void flatGroundInAirIsTheOriginalsWorldBitForBit() {
        PhysicsSettings explicit = AIR.toBuilder().habitat(Habitat.ORIGINAL).build();
        Score a = Trial.evaluate(genome(5), AIR, Blueprint.ORIGINAL, 800);
        Score b = Trial.evaluate(genome(5), explicit, Blueprint.ORIGINAL, 800);

        assertThat(Double.doubleToRawLongBits(b.fitness())).isEqualTo(Double.doubleToRawLongBits(a.fitness()));
    }

    @Test
    void waterHasNoGravityAndSlowsAMovingPart() {
        PhysicsSettings water = AIR.toBuilder().medium(Medium.WATER).build();
        Arena inWater = new Arena(water);
        Arena inAir = new Arena(AIR.withGravity(0));
        Animal wet = inWater.addAnimal(Blueprint.ORIGINAL);
        Animal dry = inAir.addAnimal(Blueprint.ORIGINAL);
        assertThat(inWater.world().getGravity().y).isZero();
        Body wetPart = inWater.world().getBodyList();
        Body dryPart = inAir.world().getBodyList();
        for (Body b = wetPart; b != null; b = b.getNext()) {
            b.setLinearVelocity(new Vec2(0, 1f));
            b.setAngularVelocity(0);
        }
        for (Body b = dryPart; b != null; b = b.getNext()) {
            b.setLinearVelocity(new Vec2(0, 1f));
            b.setAngularVelocity(0);
        }
        for (int step = 0; step < 30; step++) {
            inWater.step();
            inAir.step();
        }
        double wetY = wet.yPx(2);
        double dryY = dry.yPx(2);
        // Both rose from the same start; the one in water, slowed by the drag on its top face, less far.
        assertThat(dryY).isLessThan(wetY);
        assertThat(wetY).isLessThan(170);
    }

    @Test
    void aVaryingTerrainDrawsOneWorldPerGenerationFromTheRunsSeed() {
        Terrain hills = Terrain.of("hills", 1, java.util.List.of(), java.util.List.of(new Terrain.Feature(
                TerrainFeature.HILLS, java.util.List.of(20.0, 400.0, -200.0, 4000.0))));
        Habitat varying = new Habitat(hills, Habitat.Varies.GENERATION, Medium.AIR, Habitat.DEFAULT_DRAG);
        Habitat never = new Habitat(hills, Habitat.Varies.NEVER, Medium.AIR, Habitat.DEFAULT_DRAG);

        assertThat(never.inGeneration(1, 7)).isSameAs(never);
        Habitat g3 = varying.inGeneration(1, 3);
        assertThat(g3).isEqualTo(varying.inGeneration(1, 3));
        assertThat(g3.varies()).isEqualTo(Habitat.Varies.NEVER);
        assertThat(g3.terrain().seed()).isNotEqualTo(varying.inGeneration(1, 4).terrain().seed())
                .isNotEqualTo(varying.inGeneration(2, 3).terrain().seed());
        assertThat(g3.terrain().groundYPx(0)).isNotEqualTo(hills.groundYPx(0));
    }
}
