package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.Setting;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Reading an experiment file: the base settings above the first arm, each arm's changes, the
 * seeds; and each mistake refused as {@code file:line: problem} (moved here from the command's
 * test, which keeps one such case for the exit code and the one line).
 */
class ExperimentFileTest {
    @TempDir
    Path temp;

    private Path write(String text) throws Exception {
        return Files.writeString(temp.resolve("experiment.properties"), text, StandardCharsets.UTF_8);
    }

    @Test
    void theBaseSettingsHoldForEveryArmAndEachArmAddsItsOwn() throws Exception {
        Path file = write("""
                # a comment
                seeds = 3-5
                generations = 7
                lifespan = 100   # a trailing comment
                [base]
                [heavy]
                gravity = 600
                friction = 0.5
                """);

        Experiment experiment = ExperimentFile.read(file);

        assertThat(experiment.seeds()).isEqualTo(new Seeds(3, 5));
        assertThat(experiment.generations()).isEqualTo(7);
        assertThat(experiment.arms()).extracting(Arm::name).containsExactly("base", "heavy");
        assertThat(experiment.arms().get(0).describe()).isEqualTo("(base settings)");
        assertThat(experiment.arms().get(1).describe()).isEqualTo("gravity=600, friction=0.5");
        Experiment.Task heavy = new Experiment.Task(experiment.arm("heavy").orElseThrow(), 4);
        assertThat(experiment.config(heavy).seed()).isEqualTo(4);
        assertThat(experiment.config(heavy).generations()).isEqualTo(7);
        assertThat(experiment.config(heavy).lifespan()).isEqualTo(100);
        assertThat(experiment.config(new Experiment.Task(experiment.arms().get(0), 3)).physics())
                .isNotEqualTo(experiment.config(heavy).physics());
        assertThat(experiment.arms().get(1).overrides().get(Setting.GRAVITY).origin()).isEqualTo(file + ":7");
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', quoteCharacter = '"', value = {
        "seeds = 1-2\\n[a]\\ngravty = 100\\n          | :3: unknown setting 'gravty'",
        "seeds = 3-1\\n[a]\\n                         | :1: expected seeds as A-B",
        "seeds = 1-2\\n[a]\\n[a]\\n                    | :3: arm 'a' is named twice",
        "seeds = 1-2\\n[a]\\nseed = 4\\n               | :3: each run's seed comes from 'seeds'",
        "seeds = 1-2\\n[a/b]\\n                       | :2: an arm's name is its folder",
        "seeds = 1-2\\n[a]\\ngenerations = 3\\n        | :3: every arm runs the same generations",
        "seeds = 1-2\\njust words\\n                  | :2: expected key = value or [arm]",
        "[a]\\n                                      | : sets no seeds",
        "seeds = 1\\n                                | : names no arm",
        "seeds = 1-2\\n[a]\\nseeds = 3\\n              | :3: seeds are the experiment's: set them above the first arm",
        "seeds = 1-2\\nseeds = 3\\n[a]\\n              | :2: 'seeds' is set twice",
        "seeds = 1-2\\nlifespan = 9\\nlifespan = 8\\n[a]\\n | :3: 'lifespan' is set twice",
        "seeds = 1-2\\n[a]\\ngravity = 1\\ngravity = 2\\n | :4: 'gravity' is set twice in arm 'a'",
        "seeds = 1-2\\n[a\\n                         | :2: expected an arm as [name]",
    })
    void aMalformedFileIsRefusedWithItsFileAndLine(String text, String problem) throws Exception {
        Path file = write(text.strip().replace("\\n", "\n"));

        assertThatThrownBy(() -> ExperimentFile.read(file)).isInstanceOf(InputFileException.class)
                .hasMessageStartingWith(file + problem.strip());
    }

    @Test
    void aSettingOutOfItsRangeIsRefusedAtItsLineWhenTheFileIsRead() throws Exception {
        Path file = write("seeds = 1-2\n[a]\ngravity = 100000\n");

        assertThatThrownBy(() -> ExperimentFile.read(file)).isInstanceOf(InvalidSettingException.class)
                .hasMessageStartingWith(file + ":3: ")
                .satisfies(e -> assertThat(((InvalidSettingException) e).origin()).isEqualTo(file + ":3"));
    }

    @Test
    void aRelativeBodyFileIsTheExperimentFilesNeighbourWhereverARunStarts() throws Exception {
        Files.writeString(temp.resolve("three.body"), net.geneticreanimation.testing.TestBodies.THREE_PARTS);
        Path file = write("seeds = 1\n[three]\nbody = three.body\n");

        Experiment experiment = ExperimentFile.read(file);

        Arm arm = experiment.arms().get(0);
        assertThat(arm.describe()).isEqualTo("body=three.body");
        assertThat(arm.overrides().get(Setting.BODY).text())
                .isEqualTo(temp.toAbsolutePath().resolve("three.body").normalize().toString());
    }
}
