package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingsFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The {@code restitution} setting: the bounciness of parts and ground, none by default as in the original. */
class RestitutionTest {
    private static final PhysicsSettings PHYSICS = SimulationFixtures.PHYSICS;

    @TempDir
    Path dir;

    /** Each step's segment positions and angles, as text: a pose's arrays compare by identity. */
    private static List<String> life(PhysicsSettings physics, int steps) {
        Genome genome = Genome.random(Blueprint.ORIGINAL.genomeLength(), new SplittableRandom(7));
        Trial trial = new Trial(genome, physics, Blueprint.ORIGINAL);
        List<String> poses = new ArrayList<>();
        for (int step = 0; step < steps && trial.advance(1) == 1; step++) {
            Pose pose = trial.pose();
            poses.add(Arrays.toString(pose.xPx()) + Arrays.toString(pose.yPx()) + Arrays.toString(pose.angle()));
        }
        return poses;
    }

    @Test
    void theDefaultIsTheOriginalEnginesNoBounce() {
        assertThat(PHYSICS.restitution()).isZero();
        assertThat(PHYSICS.surface().fixture(new org.jbox2d.collision.shapes.PolygonShape()).restitution).isZero();
    }

    @Test
    void aBouncyGroundChangesTheMotion() {
        List<String> still = life(PHYSICS, 600);
        List<String> bouncy = life(PHYSICS.toBuilder().restitution(0.9).build(), 600);

        assertThat(bouncy).hasSize(still.size()).isNotEqualTo(still);
        assertThat(life(PHYSICS.toBuilder().restitution(0).build(), 600)).isEqualTo(still);
    }

    @Test
    void aRestitutionOutsideZeroToOneIsRefused() {
        assertThatThrownBy(() -> PHYSICS.toBuilder().restitution(1.5).build())
                .isInstanceOf(IllegalArgumentException.class).hasMessage("restitution must be in [0.0, 1.0], was 1.5");
    }

    @Test
    void aRunFileFromBeforeTheSettingReadsAsNoBounce() throws Exception {
        Path file = dir.resolve("run.properties");
        RunConfig bouncy = RunConfig.from(SettingsFile.defaults().with(Setting.RESTITUTION, "0.5", "test"));
        Files.writeString(file, SettingsFile.format(bouncy, "1.2.3").replaceAll("(?m)^restitution=.*\n", ""));

        assertThat(SettingsFile.read(file).has(Setting.RESTITUTION)).isFalse();
        assertThat(RunConfig.from(SettingsFile.readRun(file)).physics().restitution()).isZero();
    }
}
