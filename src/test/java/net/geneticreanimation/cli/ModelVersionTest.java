package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.sim.ModelVersion;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A run folder of a model this program does not simulate is refused, never replayed differently. */
class ModelVersionTest {
    @TempDir
    Path dir;
    private Path run;

    @BeforeEach
    void makeARunOfAnotherModel() throws IOException {
        run = dir.resolve("run");
        Cli made = Cli.run("evolve", "--out", run.toString(), "--generations", "2", "--population", "2",
                "--lifespan", "30");
        assertThat(made.exitCode()).as(made.err()).isZero();
        Path settings = run.resolve("run.properties");
        String text = Files.readString(settings);
        assertThat(text).contains("\nmodel=" + ModelVersion.NEWEST.key() + "\n");
        Files.writeString(settings, text.replace("\nmodel=" + ModelVersion.NEWEST.key() + "\n", "\nmodel=99\n"));
    }

    private static void assertRefusedNamingBothVersions(Cli result) {
        assertThat(result.exitCode()).as(result.out() + result.err()).isEqualTo(Main.USAGE);
        assertThat(result.err().strip().lines().count()).as(result.err()).isEqualTo(1);
        assertThat(result.err()).contains("run.properties:3: written for model version '99'")
                .contains("simulates model versions 1, 2 only").doesNotContain("\tat ");
    }

    @Test
    void replayRefusesIt() {
        assertRefusedNamingBothVersions(Cli.run("replay", run.resolve("best-1.txt").toString(), "--headless"));
    }

    @Test
    void resumeRefusesIt() {
        assertRefusedNamingBothVersions(Cli.run("evolve", "--resume", run.toString()));
    }
}
