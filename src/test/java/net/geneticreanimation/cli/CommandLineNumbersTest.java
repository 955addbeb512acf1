package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The command line reads numbers as the files do, prints them the same in every locale, and names what runs out. */
class CommandLineNumbersTest {
    @TempDir
    Path temp;

    private static void assertUsage(String option, String value, String... command) {
        List<String> args = new ArrayList<>(List.of(command));
        args.addAll(List.of(option, value));
        GeneticReanimation.Result result = GeneticReanimation.run(args.toArray(String[]::new));
        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).contains("'" + option + "': '" + value + "' is not a");
    }

    @Test
    void hexadecimalAndSuffixedNumbersAreRefusedAsTheFilesRefuseThem() {
        assertUsage("--threads", "0x2", "evolve");
        assertUsage("--gravity", "0x1p-1", "evolve");
        assertUsage("--gravity", "0.5f", "evolve");
        assertUsage("--seed", "7L", "evolve");
        assertUsage("--pieces", "1e1", "soak");
        assertUsage("--index", "0x0", "replay", "x.txt");
    }

    @Test
    void anArabicLocaleChangesNoDigitOfTheOutput() throws Exception {
        Locale arabic = Locale.forLanguageTag("ar-EG");
        Assumptions.assumeFalse(String.format(arabic, "%d", 7).equals("7"), "this JVM prints Latin digits in ar-EG");
        Path run = SmallRuns.run(SmallRuns.config(1, 2, 30, 4), temp.resolve("run"));
        List<String> command = new ArrayList<>(GeneticReanimation.javaCommand("replay",
                run.resolve(RunFolder.bestFileName(0)).toString(), "--headless"));
        command.add(1, "-Duser.language=ar");
        command.add(2, "-Duser.country=EG");
        Process replay = GeneticReanimation.start(temp.resolve("logs"), command);
        assertThat(replay.waitFor()).isZero();
        String out = Files.readString(temp.resolve("logs").resolve("out.txt"));
        assertThat(out).contains("(settings: ").contains(", 30 steps)").matches("[\\x00-\\x7f]*");
    }

    @Test
    void aSoakIntoAUsedFolderSaysToChooseAnotherDir() throws Exception {
        Files.createDirectories(temp.resolve("uninterrupted"));
        GeneticReanimation.Result result = GeneticReanimation.run("soak", "--generations", "4", "--lifespan", "5",
                "--dir", temp.toString());
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).hasLineCount(1).contains("--dir " + temp + " already holds uninterrupted")
                .contains("choose another --dir").doesNotContain("--resume").doesNotContain("--out");
    }

    @Test
    void aSystemThatCannotMakeTheThreadsGivesOneLine() throws Exception {
        // A limit on address space makes thread creation fail without touching the machine's settings.
        List<String> java = GeneticReanimation.javaCommand("evolve", "--threads", "1024", "--population", "1024",
                "--generations", "1", "--lifespan", "2", "--out", temp.resolve("threads").toString());
        java.add(1, "-Xmx64m");
        java.add(2, "-Xss32m");
        java.add(3, "-XX:ReservedCodeCacheSize=32m");
        java.add(4, "-XX:MaxMetaspaceSize=64m");
        String shell = "ulimit -v 2500000 && exec " + java.stream().map(GenerationReport::shellWord)
                .reduce((a, b) -> a + " " + b).orElseThrow();
        Process evolve = GeneticReanimation.start(temp.resolve("logs"), List.of("sh", "-c", shell));
        int code = evolve.waitFor();
        String err = Files.readString(temp.resolve("logs").resolve("err.txt"));
        Assumptions.assumeFalse(err.contains("initialization of VM"), "the JVM cannot start under this limit here");
        assertThat(code).isEqualTo(ExitCode.FAILURE);
        assertThat(err.lines().filter(line -> !line.contains("[warning]")).toList()).singleElement().asString()
                .startsWith("genetic-reanimation: out of resources: unable to create native thread")
                .endsWith("use fewer --threads");
    }
}
