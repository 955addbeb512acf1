package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.experiment.Arm;
import net.geneticreanimation.experiment.Experiment;
import net.geneticreanimation.experiment.ExperimentFile;
import net.geneticreanimation.sim.ModelVersion;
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

    @Test
    void theStudyRunsModelOneAsMeasuredAndItsRerunTheDefaultModel() throws Exception {
        Experiment study = ExperimentFile.read(Path.of("config", "study.properties"));
        Experiment rerun = ExperimentFile.read(Path.of("config", "study-model2.properties"));

        assertThat(study.config(new Experiment.Task(study.arms().get(0), 1)).physics().model()).isEqualTo(ModelVersion.V1);
        assertThat(rerun.arms().stream().map(Arm::name)).containsExactly("baseline", "all-inputs", "joint-servo",
                "nodes-6", "nodes-10");
        assertThat(rerun.config(new Experiment.Task(rerun.arms().get(0), 1)).physics().model())
                .isEqualTo(ModelVersion.NEWEST);
    }
}
