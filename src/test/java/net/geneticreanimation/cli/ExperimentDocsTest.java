package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.experiment.ExperimentFile;
import org.junit.jupiter.api.Test;

/** docs/experiments.md shows what the program and the Slurm test really use. */
class ExperimentDocsTest {
    private static final Path DOC = Path.of("docs", "experiments.md");

    @Test
    void theJobScriptInTheDocsIsTheOneTheSlurmTestSubmits() throws Exception {
        String script = Files.readString(Path.of("scripts", "experiment-job.sh"));
        assertThat(Files.readString(DOC)).contains("```sh\n" + script + "```");
    }

    @Test
    void theExampleInTheDocsIsTheExampleFileAndItReads() throws Exception {
        Path example = Path.of("config", "example-experiment.properties");
        String text = Files.readString(example);
        String body = text.substring(text.indexOf("# The seeds every arm runs"));
        assertThat(Files.readString(DOC)).contains("```properties\n" + body + "```");
        assertThat(ExperimentFile.read(example).arms()).hasSize(2);
        assertThat(ExperimentFile.read(Path.of("config", "study.properties")).arms().get(0).name()).isEqualTo("baseline");
    }
}
