package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.TerrainFeature;
import org.junit.jupiter.api.Test;

/** {@code follow-varies}: each generation's own follow targets under {@code generation}, the same ones under {@code never}. */
class FollowVariesTest {
    private static final PhysicsSettings FOLLOW = PhysicsSettings.builder().task(Task.FOLLOW).followSeed(1001).build();
    private static final PhysicsSettings VARYING = FOLLOW.toBuilder().followVaries(Habitat.Varies.GENERATION).build();

    @Test
    void neverKeepsTheSettingsOfEveryGeneration() {
        assertThat(FOLLOW.variesByGeneration()).isFalse();
        assertThat(FOLLOW.inGeneration(1, 7)).isSameAs(FOLLOW);
        assertThat(PhysicsSettings.builder().build().followVaries()).isEqualTo(Habitat.Varies.NEVER);
    }

    @Test
    void twoGenerationsGetDifferentTargetsAndOneGenerationTheSame() {
        assertThat(VARYING.variesByGeneration()).isTrue();
        PhysicsSettings g3 = VARYING.inGeneration(1, 3);
        assertThat(g3).isEqualTo(VARYING.inGeneration(1, 3));
        assertThat(g3.followVaries()).isEqualTo(Habitat.Varies.NEVER);
        assertThat(g3.variesByGeneration()).isFalse();
        assertThat(g3.followSeed()).isNotEqualTo(FOLLOW.followSeed())
                .isNotEqualTo(VARYING.inGeneration(1, 4).followSeed());
        // The targets come from the follow seed, not the run's.
        assertThat(VARYING.inGeneration(2, 3).followSeed()).isEqualTo(g3.followSeed());
        assertThat(VARYING.toBuilder().followSeed(1002).build().inGeneration(1, 3).followSeed())
                .isNotEqualTo(g3.followSeed());

        String g3Targets = targets(g3.followSeed());
        assertThat(targets(VARYING.inGeneration(1, 3).followSeed())).isEqualTo(g3Targets);
        assertThat(targets(VARYING.inGeneration(1, 4).followSeed())).isNotEqualTo(g3Targets);
        assertThat(targets(VARYING.inGeneration(1, 0).followSeed())).isNotEqualTo(g3Targets);
    }

    @Test
    void aVaryingTerrainAndVaryingTargetsVaryTogether() {
        Terrain hills = Terrain.of("hills", 1, List.of(), List.of(new Terrain.Feature(TerrainFeature.HILLS,
                List.of(20.0, 400.0, -200.0, 4000.0))));
        PhysicsSettings both = VARYING.toBuilder().terrain(hills).terrainVaries(Habitat.Varies.GENERATION).build();
        PhysicsSettings g2 = both.inGeneration(5, 2);
        assertThat(g2.variesByGeneration()).isFalse();
        assertThat(g2.habitat().terrain()).isEqualTo(both.habitat().inGeneration(5, 2).terrain());
        assertThat(g2.followSeed()).isEqualTo(VARYING.inGeneration(5, 2).followSeed());
    }

    /** The first ten targets of a life that stays at x = 0, as text. */
    private static String targets(long seed) {
        StringBuilder text = new StringBuilder();
        for (int k = 0; k < 10; k++) {
            text.append(Task.followTargetXPx(seed, k, 0)).append(' ');
        }
        return text.toString();
    }
}
