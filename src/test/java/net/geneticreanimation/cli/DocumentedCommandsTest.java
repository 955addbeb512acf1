package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

/**
 * Every command line that README.md and docs/*.md show in code (fenced blocks and inline
 * code) is one the program accepts: its command, options and their combinations parse, rules
 * of option groups included. The files are read when the test runs, so a line added to the
 * docs is checked too. Parsing only: files named need not exist, and a placeholder value
 * ({@code N}, {@code FILE}, {@code $s}, {@code ...}) stands for a value of the option's type.
 * Inline code that names only a command ({@code gr compare-original}, in a sentence) mentions it:
 * the command must exist.
 */
class DocumentedCommandsTest {
    /** The program as the docs call it: the alias, the installed launcher, the built jar. */
    private static final Pattern PROGRAM = Pattern.compile(
            "(?<![\\w./-])(?:gr|genetic-reanimation|java -jar target/genetic-reanimation\\.jar)(?= |$)");
    private static final Pattern INLINE_CODE = Pattern.compile("`([^`]+)`");
    private static final Pattern PLACEHOLDER = Pattern.compile("[A-Z][A-Z_]*|\\$\\w+|.*\\.\\.\\..*|<[^>]*>");

    /** One command line and where the docs show it. */
    record Documented(String place, String text, List<String> args, boolean inline) {
        /** Inline code of a command's name alone: a mention of the command in a sentence. */
        boolean mention() {
            return inline && args.size() == 1;
        }
    }

    @TestFactory
    Stream<DynamicTest> everyDocumentedCommandLineParses() throws IOException {
        return documented().stream().map(line -> DynamicTest.dynamicTest(line.place() + ": " + line.text(),
                () -> assertParses(line)));
    }

    @Test
    void theDocsShowCommandLinesToCheck() throws IOException {
        List<Documented> lines = documented();
        assertThat(lines).as("command lines found in README.md and docs/*.md").hasSizeGreaterThan(20);
        assertThat(lines).extracting(line -> line.args().isEmpty() ? "" : line.args().get(0))
                .contains("evolve", "replay", "experiment");
    }

    @Test
    void aLineTheProgramRefusesIsCaught() {
        Documented wrong = new Documented("example", "gr replay best.txt --check", List.of("replay", "best.txt",
                "--check"), false);
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> assertParses(wrong))
                .hasMessageContaining("--check needs --headless or --gif");
    }

    private static void assertParses(Documented line) {
        CommandLine commandLine = Main.commandLine(new PrintWriter(new StringWriter()),
                new PrintWriter(new StringWriter()));
        if (line.mention()) {
            assertThat(commandLine.getSubcommands()).as(line.place() + ": the command " + line.text())
                    .containsKey(line.args().get(0));
            return;
        }
        try {
            commandLine.parseArgs(withSampleValues(commandLine, line.args()).toArray(String[]::new));
        } catch (CommandLine.ParameterException e) {
            fail(line.place() + ": '" + line.text() + "' is refused: " + GroupRules.message(e));
        }
    }

    /** The command lines of README.md and docs/*.md, in file and line order. */
    private static List<Documented> documented() throws IOException {
        List<Path> files = new ArrayList<>(List.of(Path.of("README.md")));
        try (Stream<Path> docs = Files.list(Path.of("docs"))) {
            docs.filter(p -> p.toString().endsWith(".md")).sorted().forEach(files::add);
        }
        List<Documented> found = new ArrayList<>();
        for (Path file : files) {
            List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
            boolean fenced = false;
            for (int i = 0; i < lines.size(); i++) {
                String line = lines.get(i);
                if (line.strip().startsWith("```")) {
                    fenced = !fenced;
                    continue;
                }
                String place = file + ":" + (i + 1);
                if (fenced) {
                    while (line.endsWith("\\") && i + 1 < lines.size()) {
                        line = line.substring(0, line.length() - 1) + lines.get(++i);
                    }
                    addCommands(place, line, false, found);
                } else {
                    Matcher code = INLINE_CODE.matcher(line);
                    while (code.find()) {
                        addCommands(place, code.group(1), true, found);
                    }
                }
            }
        }
        return found;
    }

    /** Adds each command line in {@code code}; a program name followed by "command:" is output, not a command. */
    private static void addCommands(String place, String code, boolean inline, List<Documented> found) {
        Matcher program = PROGRAM.matcher(code);
        while (program.find()) {
            List<String> args = shellWords(code.substring(program.end()));
            if (!args.isEmpty() && args.get(0).endsWith(":")) {
                continue;
            }
            found.add(new Documented(place, code.substring(program.start()).strip(), args, inline));
        }
    }

    /** The words of a shell command, up to a comment or the end of the command ({@code ; | > < &}). */
    static List<String> shellWords(String text) {
        List<String> words = new ArrayList<>();
        StringBuilder word = null;
        char quote = 0;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (quote != 0) {
                if (c == quote) {
                    quote = 0;
                } else {
                    word.append(c);
                }
            } else if (c == '\'' || c == '"') {
                quote = c;
                word = word == null ? new StringBuilder() : word;
            } else if (c == '\\' && i + 1 < text.length()) {
                word = word == null ? new StringBuilder() : word;
                word.append(text.charAt(++i));
            } else if (Character.isWhitespace(c)) {
                if (word != null) {
                    words.add(word.toString());
                    word = null;
                }
            } else if ((c == '#' && word == null) || ";|<>&".indexOf(c) >= 0) {
                break;
            } else {
                word = word == null ? new StringBuilder() : word;
                word.append(c);
            }
        }
        if (word != null) {
            words.add(word.toString());
        }
        return words;
    }

    /**
     * {@code args} with each placeholder given as an option's value replaced by a value of the
     * option's type, and each word that only elides ("...") left out.
     */
    private static List<String> withSampleValues(CommandLine root, List<String> args) {
        List<String> result = new ArrayList<>();
        CommandLine command = root;
        for (int i = 0; i < args.size(); i++) {
            String arg = args.get(i);
            if (command.getSubcommands().containsKey(arg)) {
                command = command.getSubcommands().get(arg);
                result.add(arg);
                continue;
            }
            if (arg.equals("...")) {
                continue;
            }
            OptionSpec option = arg.startsWith("--") && !arg.contains("=")
                    ? command.getCommandSpec().findOption(arg) : null;
            result.add(arg);
            if (option != null && option.arity().max() > 0 && i + 1 < args.size()) {
                String value = args.get(++i);
                result.add(PLACEHOLDER.matcher(value).matches() ? sample(option.type()) : value);
            }
        }
        return result;
    }

    private static String sample(Class<?> type) {
        if (type == int.class || type == Integer.class || type == long.class || type == Long.class
                || type == double.class || type == Double.class) {
            return "1";
        }
        return type == boolean.class || type == Boolean.class ? "true" : "x";
    }
}
