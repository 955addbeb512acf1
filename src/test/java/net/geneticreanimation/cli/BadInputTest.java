package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Every mistake a user can make gets one line naming the problem, exit code 2, and no stack trace. */
class BadInputTest {
    @TempDir
    Path dir;
    private Path malformed;
    private Path badConfig;

    @BeforeEach
    void writeBadFiles() throws IOException {
        malformed = dir.resolve("malformed.txt");
        Files.writeString(malformed, "#\n#\n#\n1\n25\n1.0 0.5 oops\n");
        badConfig = dir.resolve("bad.properties");
        Files.writeString(badConfig, "# mine\npopulation=1\n");
    }

    private static void assertOneLineError(Result result, int expectedCode, String expectedText) {
        assertThat(result.exitCode()).as(result.err()).isEqualTo(expectedCode);
        assertThat(result.err().strip()).contains(expectedText);
        assertThat(result.err().strip().lines().count()).as(result.err()).isEqualTo(1);
        assertThat(result.err()).doesNotContain("Exception").doesNotContain("\tat ");
    }

    private Result evolve(String... options) {
        String[] args = new String[options.length + 3];
        args[0] = "evolve";
        args[1] = "--out";
        args[2] = dir.resolve("run").toString();
        System.arraycopy(options, 0, args, 3, options.length);
        return run(args);
    }

    @Test
    void populationBelowTwo() {
        assertOneLineError(evolve("--population", "1"), 2, "--population: population must be in 2..100000, was 1");
    }

    @Test
    void ratesOutsideZeroToOne() {
        assertOneLineError(evolve("--crossover-rate", "1.5"), 2, "--crossover-rate: crossover-rate must be in [0.0, 1.0], was 1.5");
        assertOneLineError(evolve("--mutation-rate", "-0.1"), 2, "--mutation-rate: mutation-rate must be in [0.0, 1.0], was -0.1");
    }

    @Test
    void lifeSpanGenerationsAndThreadsBelowOne() {
        assertOneLineError(evolve("--lifespan", "0"), 2, "--lifespan: lifespan must be in 1..10000000, was 0");
        assertOneLineError(evolve("--generations", "0"), 2, "--generations: generations must be in 1..10000000, was 0");
        assertOneLineError(evolve("--threads", "0"), 2, "--threads must be in 1..1024, was 0");
    }

    @Test
    void unknownOptionAndMalformedNumber() {
        assertOneLineError(evolve("--populaton", "5"), 2, "Unknown options: '--populaton'");
        assertOneLineError(evolve("--population", "ten"), 2, "Invalid value for option '--population': 'ten' is not a whole number");
    }

    @Test
    void missingOrMalformedStartingPopulation() {
        Path missing = dir.resolve("missing.txt");
        assertOneLineError(evolve("--from", missing.toString()), 2, missing + ": no such file");
        assertOneLineError(evolve("--from", malformed.toString()), 2, malformed + ":6: expected 26 numbers");
    }

    @Test
    void badConfigFileNamesItsLine() {
        assertOneLineError(evolve("--config", badConfig.toString()), 2, badConfig + ":2: population must be in 2..100000, was 1");
        assertOneLineError(evolve("--config", dir.resolve("none.properties").toString()), 2, "none.properties: no such file");
    }

    @Test
    void aCommandLineOptionOverridesTheConfigFile() {
        Result run = evolve("--config", badConfig.toString(), "--population", "3", "--generations", "1", "--lifespan", "10");
        assertThat(run.exitCode()).as(run.err()).isZero();
    }

    @Test
    void replayOfABadFileOrIndex() throws IOException {
        assertOneLineError(run("replay", malformed.toString(), "--headless"), 2, malformed + ":6:");
        Path good = dir.resolve("good.txt");
        Files.writeString(good, "#\n#\n#\n1\n25\n1.0 " + "0.5 ".repeat(25) + "\n");
        assertOneLineError(run("replay", good.toString(), "--headless", "--index", "3"), 2,
                good + ": has 1 individuals; index 3 is outside 0..0");
        assertOneLineError(run("replay", good.toString(), "--check"), 2, "--check needs --headless");
        assertOneLineError(run("replay"), 2, "Missing required parameter: 'FILE'");
    }

    @Test
    void anOutputFolderThatCannotBeCreatedIsRefusedWithExitTwo() throws IOException {
        Path file = dir.resolve("plain-file");
        Files.writeString(file, "not a folder");
        Result run = run("evolve", "--out", file.resolve("run").toString(), "--generations", "1");
        assertOneLineError(run, 2, "cannot create the folder");
    }

    @Test
    void anExistingRunIsNeverOverwritten() throws IOException {
        Path out = dir.resolve("run");
        assertThat(evolve("--generations", "1", "--lifespan", "10", "--population", "2").exitCode()).isZero();
        byte[] before = Files.readAllBytes(out.resolve("generation-0.txt"));
        assertOneLineError(evolve("--generations", "1", "--lifespan", "20"), 2, "already holds a run");
        assertThat(Files.readAllBytes(out.resolve("generation-0.txt"))).isEqualTo(before);
    }

    @Test
    void bodyAndBrainSettingsOutOfRange() {
        assertOneLineError(evolve("--segments", "1"), 2, "--segments: segments must be in 2..12, was 1");
        assertOneLineError(evolve("--segments", "99"), 2, "--segments: segments must be in 2..12, was 99");
        assertOneLineError(evolve("--inputs", "smell"), 2, "--inputs: inputs must list names from "
                + net.geneticreanimation.base.Keyed.keys(net.geneticreanimation.creature.SensorKind.ALL) + ", separated by commas; 'smell' is none of them");
        assertOneLineError(evolve("--inputs", ""), 2, "--inputs: inputs must name at least one of "
                + net.geneticreanimation.base.Keyed.keys(net.geneticreanimation.creature.SensorKind.ALL) + ", was empty");
        assertOneLineError(evolve("--inputs", "height,sine,height"), 2, "--inputs: inputs names 'height' twice");
        assertOneLineError(evolve("--sine-period", "0"), 2, "--sine-period: sine-period must be in 2..1000000, was 0");
        assertOneLineError(evolve("--free-nodes", "51"), 2, "--free-nodes: free-nodes must be in 0..50, was 51");
        assertThat(dir.resolve("run")).doesNotExist();
    }

    @Test
    void anEmptyInputListInAConfigFileNamesItsLine() throws IOException {
        Path config = dir.resolve("inputs.properties");
        Files.writeString(config, "# no senses\ninputs =\n");
        assertOneLineError(evolve("--config", config.toString()), 2, config + ":2: inputs must name at least one of "
                + net.geneticreanimation.base.Keyed.keys(net.geneticreanimation.creature.SensorKind.ALL) + ", was empty");
    }

    @Test
    void aPopulationOfAnotherGenomeSizeNamesBothSizesAndTheSettings() throws IOException {
        Path population = dir.resolve("original.txt");
        StringBuilder text = new StringBuilder("#\n#\n#\n2\n25\n");
        for (int i = 0; i < 2; i++) {
            text.append("1.0").append(" 0.5".repeat(25)).append('\n');
        }
        Files.writeString(population, text);
        // Three segments, height and contact: 2 + 3 inputs against 2 joints, one free node: 6 nodes.
        assertOneLineError(evolve("--from", population.toString(), "--segments", "3", "--inputs", "height,contact"), 2,
                population + ":5: genotype size 25 does not fit the animal's brain, which needs 36 weights "
                        + "(segments=3, inputs=height,contact, free-nodes=1: 6 nodes)");
    }

    // Moved here from OptionGroupRulesTest: The modes of replay and experiment, as their option groups declare them: a broken rule is one line, exit 2, in the user's words ("--check needs --headless or --gif"), before anything is read (the files named here do not exist).
    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "replay best.txt --check                              | --check needs --headless or --gif",
        "replay best.txt --trace t.csv                        | --trace needs --headless or --gif",
        "replay best.txt --check --trace t.csv                | --check and --trace need --headless or --gif",
        "replay best.txt --headless --csv out.csv             | --csv needs --all",
        "experiment e.properties --out x --tasks --report     | --tasks and --report cannot be combined",
        "experiment e.properties --out x --report --compare a,b --tasks | --report and --tasks cannot be combined",
        "experiment e.properties --out x --compare a,b        | --compare needs --report",
        "experiment e.properties --out x --tasks --compare a,b | --compare needs --report",
    })
    void aBrokenGroupRuleIsOneLineInTheUsersWords(String commandLine, String message) {
        String[] args = commandLine.strip().split(" +");
        GeneticReanimation.Result result = GeneticReanimation.run(args);

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).startsWith("genetic-reanimation " + args[0] + ": " + message + " (");
    }
}
