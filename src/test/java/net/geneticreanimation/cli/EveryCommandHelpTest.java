package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import net.geneticreanimation.gui.View;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Model.PositionalParamSpec;

/**
 * {@code COMMAND --help} for every command the program registers (read from picocli, so a new
 * command is checked without being listed here): it exits 0 and prints a usage line, the
 * command's description and every option and parameter with a description of its own.
 */
class EveryCommandHelpTest {
    /** The command line as {@link Main#run} builds it, with the generated settings options. */
    private static CommandLine program() {
        CommandLine root = new CommandLine(new Main());
        SettingsOptions.addSettingOptions(root);
        return root;
    }

    /** Every command below the top one, each once (aliases are the same command), as its words. */
    static Stream<String> commands() {
        List<String> names = new ArrayList<>();
        collect(program(), names);
        assertThat(names).as("registered commands").contains("evolve", "replay", "gui");
        return names.stream();
    }

    private static void collect(CommandLine parent, List<String> names) {
        Set<CommandLine> seen = new LinkedHashSet<>(parent.getSubcommands().values());
        for (CommandLine command : seen) {
            String qualified = command.getCommandSpec().qualifiedName(" ");
            names.add(qualified.substring(qualified.indexOf(' ') + 1));
            collect(command, names);
        }
    }

    private static CommandSpec spec(String command) {
        CommandLine found = program();
        for (String word : command.split(" ")) {
            found = found.getSubcommands().get(word);
        }
        return found.getCommandSpec();
    }

    /** {@code text} as help prints it, its line breaks (picocli's %n among them) made single spaces. */
    private static String words(String text) {
        return text.replace("%n", " ").replaceAll("\\s+", " ").strip();
    }

    @ParameterizedTest
    @MethodSource("commands")
    void helpExitsZeroWithAUsageLineAndTheDescription(String command) {
        GeneticReanimation.Result help = GeneticReanimation.run((command + " --help").split(" "));

        assertThat(help.exitCode()).as(help.err()).isZero();
        assertThat(help.err()).isEmpty();
        assertThat(help.out().lines()).as(help.out()).anyMatch(line -> line.startsWith("Usage: genetic-reanimation " + command + " "));
        String[] description = spec(command).usageMessage().description();
        assertThat(description).as("the description of " + command).isNotEmpty();
        assertThat(String.join(" ", description)).isNotBlank();
        // Its first words as printed (help wraps lines, so compare with spaces normalised).
        List<String> first = List.of(words(description[0]).split(" "));
        String opening = String.join(" ", first.subList(0, Math.min(4, first.size())));
        assertThat(words(help.out())).as("the description of " + command).contains(opening);
    }

    @ParameterizedTest
    @MethodSource("commands")
    void helpDocumentsEveryOptionAndParameter(String command) {
        String help = GeneticReanimation.run((command + " --help").split(" ")).out();
        CommandSpec spec = spec(command);

        for (OptionSpec option : spec.options()) {
            if (!option.hidden()) {
                assertThat(help).as(command + " " + option.longestName()).contains(option.longestName());
                assertDescribed(command + " " + option.longestName(), option);
            }
        }
        for (PositionalParamSpec parameter : spec.positionalParameters()) {
            if (!parameter.hidden()) {
                assertThat(help).as(command + " " + parameter.paramLabel()).contains(parameter.paramLabel());
                assertDescribed(command + " " + parameter.paramLabel(), parameter);
            }
        }
    }

    private static void assertDescribed(String what, ArgSpec arg) {
        assertThat(arg.description()).as(what + " has a description").isNotEmpty();
        assertThat(String.join(" ", arg.description())).as(what + " has a description").isNotBlank();
    }

    // Moved here from HelpTest
    @Test
    void rootHelpListsTheCommands() {
        Result help = run("--help");
        assertThat(help.exitCode()).isZero();
        assertThat(help.out()).contains("genetic-reanimation").contains("evolve").contains("replay");
    }

    @Test
    void evolveHelpShowsTheBuiltInDefaults() {
        Result help = run("evolve", "--help");
        assertThat(help.exitCode()).isZero();
        assertThat(help.out())
                .contains("--generations=N").contains("(default: 50)")
                .contains("(default: 0.7)").contains("(default: 0.01)").contains("4000)")
                .contains("--threads").contains("--from").contains("--out").contains("--config");
    }

    @Test
    void everyDeclaredSettingIsAnOptionWithItsRangeAndDefault() {
        Result help = run("evolve", "--help");
        for (net.geneticreanimation.io.Setting setting : net.geneticreanimation.io.Setting.values()) {
            assertThat(help.out()).as(setting.key()).contains("--" + setting.key() + "=" + setting.paramLabel());
        }
        assertThat(help.out()).contains("Settings: Body and brain").contains("--segments=N")
                .contains("--inputs=LIST").contains("(default: height)").contains("--sine-period=STEPS")
                .contains("--free-nodes=N");
    }

    @Test
    void versionIsTheBuildVersion() {
        Result version = run("--version");
        assertThat(version.exitCode()).isZero();
        assertThat(version.out().strip()).isEqualTo("genetic-reanimation " + Version.current());
        assertThat(Version.current()).matches("\\d+\\.\\d+\\.\\d+.*");
    }

    // Moved here from GuiShowOptionTest: gui --show: its names come from the registry of views.
    @Test
    void theHelpListsEveryViewOfTheRegistry() {
        var result = GeneticReanimation.run("gui", "--help");
        assertThat(result.exitCode()).isZero();
        assertThat(result.out().replaceAll("\\s+", " ")).contains("any of: " + View.keys());
        for (View view : View.values()) {
            assertThat(result.out()).contains(view.key());
        }
    }

    @Test
    void aWrongViewNameIsOneLineAndExitTwo() {
        var result = GeneticReanimation.run("gui", "--show", "brain,heart");
        assertThat(result.exitCode()).isEqualTo(2);
        assertThat(result.err().strip()).doesNotContain("\n")
                .contains("--show: no view 'heart'; the views are " + View.keys());
    }
}
