package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.sim.ModelVersion;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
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
        run = SmallRuns.evolve("--generations", "2", "--population", "2", "--lifespan", "30").into(dir.resolve("run"));
        Path settings = run.resolve("run.properties");
        String text = Files.readString(settings);
        assertThat(text).contains("\nmodel=" + ModelVersion.NEWEST.key() + "\n");
        Files.writeString(settings, text.replace("\nmodel=" + ModelVersion.NEWEST.key() + "\n", "\nmodel=4\n"));
    }

    private static void assertRefusedNamingBothVersions(Result result) {
        assertThat(result.exitCode()).as(result.out() + result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip().lines().count()).as(result.err()).isEqualTo(1);
        assertThat(result.err()).contains("run.properties:3: written for model version '4'")
                .contains("simulates model versions 1, 2, 3 only").doesNotContain("\tat ");
    }

    @Test
    void replayRefusesIt() {
        assertRefusedNamingBothVersions(run("replay", run.resolve("best-1.txt").toString(), "--headless"));
    }

    @Test
    void resumeRefusesIt() {
        assertRefusedNamingBothVersions(run("evolve", "--resume", run.toString()));
    }

    @Test
    void anUnknownModelOnTheCommandLineIsRefusedNamingTheKnownOnes() {
        Result result = run("evolve", "--model", "4", "--out", dir.resolve("new").toString());

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip())
                .isEqualTo("--model: must be one of the model versions this program simulates, 1, 2, 3; was '4'");
        assertThat(dir.resolve("new")).doesNotExist();
    }
}
