package net.geneticreanimation.cli;

import net.geneticreanimation.testing.GeneticReanimation;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.RunFolder;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code --restitution} and {@code restitution=} in a settings file: recorded, replayable, checked. */
class RestitutionOptionTest {
    @TempDir
    Path temp;

    @Test
    void aBouncyRunRecordsItsRestitutionAndReplaysExactly() throws IOException {
        Path out = temp.resolve("bouncy");
        GeneticReanimation.Result run = GeneticReanimation.run("evolve", "--seed", "4", "--population", "5", "--lifespan", "300", "--generations", "2",
                "--restitution", "0.5", "--out", out.toString());
        assertThat(run.exitCode()).as(run.err()).isZero();

        assertThat(Files.readString(out.resolve(RunFolder.SETTINGS))).contains("\nrestitution=0.5\n");
        GeneticReanimation.Result replay = GeneticReanimation.run("replay", out.resolve(RunFolder.bestFileName(1)).toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.out() + replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void aRestitutionAboveOneIsRefusedInOneLine() {
        Path out = temp.resolve("refused");
        GeneticReanimation.assertRefusedInOneLine("--restitution: restitution must be in [0.0, 1.0], was 1.5", out,
                "evolve", "--restitution", "1.5", "--out", out.toString());
    }

    @Test
    void aNegativeRestitutionInASettingsFileIsRefusedNamingItsLine() throws IOException {
        Path config = temp.resolve("bad.properties");
        Files.writeString(config, "# a bad ground\nrestitution=-0.1\n");
        Path out = temp.resolve("refused");
        GeneticReanimation.assertRefusedInOneLine(config + ":2: restitution must be in [0.0, 1.0], was -0.1", out,
                "evolve", "--config", config.toString(), "--out", out.toString());
    }
}
