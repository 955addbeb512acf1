package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Hostile files through the command line: one line naming file, line and problem; exit 2; no stack trace. */
class HostileInputCommandTest {
    @TempDir
    Path temp;

    private static void assertRefused(GeneticReanimation.Result result, String firstWords) {
        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).startsWith(firstWords).hasLineCount(1).doesNotContain("Exception").doesNotContain("\tat ");
    }

    private Path junk() throws Exception {
        byte[] bytes = new byte[4096];
        new java.util.SplittableRandom(3).nextBytes(bytes);
        return Files.write(temp.resolve("junk.bin"), bytes);
    }

    @Test
    void evolveFromBinaryJunk() throws Exception {
        Path junk = junk();
        assertRefused(GeneticReanimation.run("evolve", "--from", junk.toString(), "--out", temp.resolve("run").toString()),
                junk + ":1: expected header comment line 1 of 3");
        assertThat(temp.resolve("run")).doesNotExist();
    }

    @Test
    void evolveFromAPopulationOfAnotherCreature() throws Exception {
        Path file = Files.writeString(temp.resolve("other.txt"), PopulationFile.HEADER + "2\n16\n");
        assertRefused(GeneticReanimation.run("evolve", "--from", file.toString()),
                file + ":5: genotype size 16 does not fit the animal's brain, which needs 25 weights");
    }

    @Test
    void evolveWithAConfigHoldingInfinity() throws Exception {
        Path config = Files.writeString(temp.resolve("bad.properties"), "# mine\ngravity=Infinity\n");
        assertRefused(GeneticReanimation.run("evolve", "--config", config.toString()),
                config + ":2: gravity must be a finite decimal number, was 'Infinity'");
    }

    @Test
    void evolveWithAConfigOutsideTheStableRange() throws Exception {
        Path config = Files.writeString(temp.resolve("unstable.properties"), "servo-max-torque=1e6\r\n");
        assertRefused(GeneticReanimation.run("evolve", "--config", config.toString()),
                config + ":1: servo-max-torque must be in [0.01, 10000.0], was 1000000.0");
    }

    @Test
    void replayOfBinaryJunk() throws Exception {
        Path junk = junk();
        assertRefused(GeneticReanimation.run("replay", junk.toString(), "--headless"), junk + ":1: ");
    }

    @Test
    void resumeOfAFolderWhoseSettingsAreJunk() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("run"));
        Files.write(folder.resolve(RunFolder.SETTINGS), "\u0000\u0001garbage".getBytes(StandardCharsets.ISO_8859_1));
        assertRefused(GeneticReanimation.run("evolve", "--resume", folder.toString()),
                folder.resolve(RunFolder.SETTINGS) + ":1: expected key=value");
    }

    @Test
    void resumeOfARunWhoseSettingsLeftTheStableRange() throws Exception {
        Path folder = SmallRuns.run(SmallRuns.config(2, 3, 10, 1), temp.resolve("old"));
        Path settings = folder.resolve(RunFolder.SETTINGS);
        Files.writeString(settings, Files.readString(settings).replaceAll("metres-per-pixel=.*", "metres-per-pixel=0.001"));
        assertRefused(GeneticReanimation.run("evolve", "--resume", folder.toString()),
                settings + ":12: metres-per-pixel must be in [0.01, 0.5], was 0.001");
    }

    @Test
    void resumeOfAMissingFolder() {
        Path missing = temp.resolve("missing");
        assertRefused(GeneticReanimation.run("evolve", "--resume", missing.toString()), missing + ": no such run folder");
    }

    @Test
    void resumeWithSettingsOfItsOwn() {
        assertRefused(GeneticReanimation.run("evolve", "--resume", temp.toString(), "--seed", "3", "--lifespan", "9"),
                "genetic-reanimation evolve: --resume continues with the run's own settings and folder; "
                        + "it cannot be combined with --seed, --lifespan");
    }

    @Test
    void numbersNoRunCanUseAreRefusedWithTheirFileAndLine() throws Exception {
        Path experiment = Files.writeString(temp.resolve("gen.properties"), "seeds = 1\ngenerations = 20000000\n[a]\n");
        assertRefused(GeneticReanimation.run("experiment", experiment.toString(), "--out", temp.resolve("x").toString(),
                "--tasks"), experiment + ":2: generations must be in 1..10000000, was 20000000");
        Path run = SmallRuns.run(SmallRuns.config(4, 3, 10, 1), temp.resolve("run"));
        Path stats = run.resolve(RunFolder.STATS);
        java.util.List<String> lines = new java.util.ArrayList<>(Files.readAllLines(stats));
        lines.set(4, "3,-1.0E308,1.0E308,1.0E308,0");
        Files.writeString(stats, String.join("\n", lines) + "\n");
        assertRefused(GeneticReanimation.run("plot", run.toString(), "--out", temp.resolve("p.png").toString()),
                stats + ":5: records fitness -1.0E308, which no life of this run can score");
        assertThat(temp.resolve("p.png")).doesNotExist();
    }

    @Test
    void tasksOfAPathWithALineBreakAreRefusedRatherThanSplit() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("two\nlines"));
        Path experiment = Files.writeString(folder.resolve("e.properties"), "seeds = 1-2\n[a]\n");
        GeneticReanimation.Result result = GeneticReanimation.run("experiment", experiment.toString(), "--out",
                temp.resolve("x").toString(), "--tasks");
        assertRefused(result, "genetic-reanimation experiment: the path '");
        assertThat(result.err()).contains("holds a line break");
        assertThat(result.out()).isEmpty();
    }

    @Test
    void tasksOfAnExperimentReadFromAPipeAreRefused() throws Exception {
        Path logs = temp.resolve("logs");
        Process tasks = GeneticReanimation.start(logs, "experiment", "/dev/stdin", "--out", temp.resolve("x").toString(),
                "--tasks");
        try (java.io.OutputStream in = tasks.getOutputStream()) {
            in.write("seeds = 1-2\n[a]\n".getBytes(StandardCharsets.US_ASCII));
        }
        assertThat(tasks.waitFor()).isEqualTo(ExitCode.USAGE);
        assertThat(Files.readString(logs.resolve("out.txt"))).isEmpty();
        assertThat(Files.readString(logs.resolve("err.txt"))).hasLineCount(1).contains("/dev/stdin is not a regular"
                + " file (a pipe?); each task reads the experiment file again");
    }

    @Test
    void messagesNameEachThingOnceAndAsItIs() throws Exception {
        Path experiment = Files.writeString(temp.resolve("gen0.properties"), "seeds = 1\ngenerations = 99999999999\n"
                + "[a]\n");
        assertRefused(GeneticReanimation.run("experiment", experiment.toString(), "--out", temp.resolve("x").toString(),
                "--tasks"), experiment + ":2: generations must be in 1..10000000, was 99999999999");

        Path empty = Files.createDirectories(temp.resolve("empty"));
        GeneticReanimation.Result replay = GeneticReanimation.run("replay", empty.toString(), "--headless");
        assertRefused(replay, empty + ": is a folder that holds no run");
        assertThat(replay.err()).doesNotContain("is a run folder");

        Path run = SmallRuns.run(SmallRuns.config(2, 3, 10, 1), temp.resolve("run"));
        String[] plot = new String[23];
        plot[0] = "plot";
        java.util.Arrays.fill(plot, 1, 22, run.toString());
        plot[22] = "--out=" + temp.resolve("many.png");
        GeneticReanimation.Result many = GeneticReanimation.run(plot);
        assertThat(many.exitCode()).as(many.err()).isZero();
        assertThat(many.out()).contains("(800 x 8000, 21 runs)");

        // Under a locale without UTF-8, a name with non-ASCII letters: one line naming the locale.
        ProcessBuilder builder = new ProcessBuilder(GeneticReanimation.javaCommand("evolve", "--out",
                temp.resolve("\u00e9t\u00e9").toString()));
        builder.environment().put("LC_ALL", "C");
        builder.environment().put("LANG", "C");
        builder.redirectErrorStream(true).redirectOutput(temp.resolve("c.txt").toFile());
        assertThat(builder.start().waitFor()).isEqualTo(ExitCode.USAGE);
        assertThat(Files.readAllLines(temp.resolve("c.txt"))).singleElement().asString()
                .contains("cannot be a file name here: the system's character set").doesNotContain("Malformed");
    }
}
