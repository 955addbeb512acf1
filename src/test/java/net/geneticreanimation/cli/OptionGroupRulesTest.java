package net.geneticreanimation.cli;

import net.geneticreanimation.testing.GeneticReanimation;
import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The modes of replay and experiment, as their option groups declare them: a broken rule is one
 * line, exit 2, in the user's words ("--check needs --headless or --gif"), before anything is
 * read (the files named here do not exist).
 */
class OptionGroupRulesTest {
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

        assertThat(result.exitCode()).isEqualTo(Main.USAGE);
        assertThat(result.err()).hasLineCount(1).startsWith("genetic-reanimation " + args[0] + ": " + message + " (");
    }
}
