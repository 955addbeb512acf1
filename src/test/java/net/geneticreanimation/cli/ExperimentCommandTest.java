package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.Folders;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The experiment command on a small real experiment: its folders are ordinary runs, a rerun
 * skips finished runs and resumes cut-short ones, its tasks run anywhere, bad files are refused.
 */
class ExperimentCommandTest {
    static final int GENERATIONS = 4;
    static final String EXPERIMENT = """
            # a small experiment
            seeds = 1-2
            generations = %d
            lifespan = 150
            population = 4
            mutation-rate = 0.2

            [base]

            [heavy]   # inline comments are allowed
            gravity = 100
            """.formatted(GENERATIONS);
    static final String[] ARMS = {"base", "heavy"};
    static final long[] SEEDS = {1, 2};

    @TempDir
    static Path shared;
    @TempDir
    Path temp;

    static Path file;
    static Path uninterrupted;

    @BeforeAll
    static void runTheExperimentOnce() throws Exception {
        file = Files.writeString(shared.resolve("small.properties"), EXPERIMENT);
        uninterrupted = shared.resolve("uninterrupted");
        var result = GeneticReanimation.run("experiment", file.toString(), "--out", uninterrupted.toString(),
                "--jobs", "2");
        assertThat(result.exitCode()).as(result.err()).isZero();
    }

    /** Asserts that every run folder of the two experiment folders holds the same bytes. */
    static void assertSameRuns(Path actual, Path expected) {
        for (String arm : ARMS) {
            for (long seed : SEEDS) {
                Path run = Path.of(arm, "seed-" + seed);
                assertThat(actual.resolve(run).resolve(RunFolder.STATS)).exists();
                assertIdentical(actual.resolve(run), expected.resolve(run));
            }
        }
    }

    /** A copy of the uninterrupted experiment's folder, every arm's and run's files included. */
    static Path copyOfTheExperiment(Path to) {
        Path copy = Folders.copy(uninterrupted, to);
        for (String arm : ARMS) {
            Folders.copy(uninterrupted.resolve(arm), copy.resolve(arm));
            for (long seed : SEEDS) {
                Folders.copy(uninterrupted.resolve(arm).resolve("seed-" + seed), copy.resolve(arm).resolve("seed-" + seed));
            }
        }
        return copy;
    }

    @Test
    void everyRunEqualsTheSameRunMadeWithEvolve() throws Exception {
        Path heavy = Files.writeString(temp.resolve("heavy.properties"), "gravity=100\n");
        SmallRuns.Evolve base = SmallRuns.evolve("--generations", Integer.toString(GENERATIONS), "--lifespan", "150",
                "--population", "4", "--mutation-rate", "0.2", "--threads", "2");
        for (String arm : ARMS) {
            for (long seed : SEEDS) {
                SmallRuns.Evolve run = base.and("--seed", Long.toString(seed));
                if (arm.equals("heavy")) {
                    run = run.and("--config", heavy.toString());
                }
                run.into(temp.resolve(arm).resolve("seed-" + seed));
            }
        }
        assertSameRuns(temp, uninterrupted);
    }

    @Test
    void aRerunSkipsFinishedRunsAndChangesNothing() {
        Path again = copyOfTheExperiment(temp.resolve("again"));

        var result = GeneticReanimation.run("experiment", file.toString(), "--out", again.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains("All 4 runs already finished; nothing to run");
        assertSameRuns(again, uninterrupted);
    }

    @Test
    void aRunCutShortIsResumedAndEndsAsAnUninterruptedOne() throws Exception {
        Path cut = temp.resolve("cut");
        var first = GeneticReanimation.run("experiment", file.toString(), "--out", cut.toString(), "--seeds", "1");
        assertThat(first.exitCode()).as(first.err()).isZero();
        // As a crash after generation 1 leaves it: stats.csv with two generations, files of a third.
        Path run = cut.resolve("heavy").resolve("seed-1");
        List<String> stats = Files.readAllLines(run.resolve(RunFolder.STATS));
        Files.writeString(run.resolve(RunFolder.STATS), String.join("\n", stats.subList(0, 3)) + "\n");
        Files.delete(run.resolve(RunFolder.bestFileName(2)));
        for (int g = 3; g < GENERATIONS; g++) {
            Files.delete(run.resolve(RunFolder.generationFileName(g)));
            Files.delete(run.resolve(RunFolder.bestFileName(g)));
        }

        var result = GeneticReanimation.run("experiment", file.toString(), "--out", cut.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains("1 of 4 runs already finished, 6 of 16 generations on disk");
        assertSameRuns(cut, uninterrupted);
    }

    @Test
    void aCutShortRunWhoseLastGenerationWasEditedIsRefusedNotContinued() throws Exception {
        Path cut = temp.resolve("edited");
        var first = GeneticReanimation.run("experiment", file.toString(), "--out", cut.toString(), "--seeds", "1",
                "--arm", "base");
        assertThat(first.exitCode()).as(first.err()).isZero();
        // Cut short after generation 1, whose first worm then had a weight changed by hand.
        Path run = cut.resolve("base").resolve("seed-1");
        List<String> stats = Files.readAllLines(run.resolve(RunFolder.STATS));
        Files.writeString(run.resolve(RunFolder.STATS), String.join("\n", stats.subList(0, 3)) + "\n");
        for (int g = 2; g < GENERATIONS; g++) {
            Files.delete(run.resolve(RunFolder.generationFileName(g)));
            Files.delete(run.resolve(RunFolder.bestFileName(g)));
        }
        Path last = run.resolve(RunFolder.generationFileName(1));
        List<String> lines = new ArrayList<>(Files.readAllLines(last));
        String[] fields = lines.get(5).split(" ");
        fields[1] = fields[1].startsWith("-") ? "0.5" : "-0.5";
        lines.set(5, String.join(" ", fields));
        Files.write(last, lines);
        Path before = Folders.copy(run, temp.resolve("before"));

        var result = GeneticReanimation.run("experiment", file.toString(), "--out", cut.toString(), "--seeds", "1",
                "--arm", "base");

        assertThat(result.exitCode()).isNotZero();
        assertThat(result.err()).contains(last + ":6:").contains("simulating it again gives")
                .doesNotContain("Exception");
        assertIdentical(run, before);
    }

    @Test
    void aKilledExperimentRunAgainEndsByteIdentical() throws Exception {
        Path killed = Files.createDirectories(temp.resolve("killed"));
        String longer = EXPERIMENT.replace("generations = " + GENERATIONS, "generations = 40");
        Path longFile = Files.writeString(temp.resolve("long.properties"), longer);
        Process process = GeneticReanimation.start(temp.resolve("logs"), "experiment", longFile.toString(), "--out",
                killed.toString(), "--jobs", "2");
        Path watched = killed.resolve("base").resolve("seed-1");
        Files.createDirectories(watched);
        assertThat(GeneticReanimation.awaitFile(watched, RunFolder.generationFileName(12), process::isAlive))
                .as("generation 12 written before the process ended").isTrue();
        process.destroyForcibly();
        assertThat(process.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(killed.resolve("heavy").resolve("seed-2").resolve(RunFolder.bestFileName(39)))
                .as("killed before the end").doesNotExist();

        var resumed = GeneticReanimation.run("experiment", longFile.toString(), "--out", killed.toString());
        Path reference = temp.resolve("reference");
        var whole = GeneticReanimation.run("experiment", longFile.toString(), "--out", reference.toString());

        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        assertThat(whole.exitCode()).as(whole.err()).isZero();
        assertSameRuns(killed, reference);
    }

    @Test
    void theTasksAreSelfContainedCommandsThatMakeTheSameRuns() throws Exception {
        Path viaTasks = temp.resolve("tasks");
        var tasks = GeneticReanimation.run("experiment", file.toString(), "--out", viaTasks.toString(), "--tasks");
        assertThat(tasks.exitCode()).as(tasks.err()).isZero();
        List<String> lines = tasks.out().lines().toList();
        assertThat(lines).hasSize(ARMS.length * SEEDS.length);
        assertThat(lines.get(0)).contains(" experiment ").contains("--arm base --seeds 1 --jobs 1");

        for (String line : lines) {
            // From another folder, as a cluster node would run it.
            Process process = new ProcessBuilder("sh", "-c", line).directory(temp.toFile()).redirectErrorStream(true)
                    .redirectOutput(temp.resolve("task.log").toFile()).start();
            assertThat(process.waitFor(120, TimeUnit.SECONDS)).isTrue();
            assertThat(process.exitValue()).as(Files.readString(temp.resolve("task.log"))).isZero();
        }
        assertSameRuns(viaTasks, uninterrupted);
    }

    @Test
    void seedsAndGenerationsCanBeOverriddenForATrial() throws Exception {
        Path trial = temp.resolve("trial");
        var result = GeneticReanimation.run("experiment", file.toString(), "--out", trial.toString(), "--seeds", "7-7",
                "--generations", "2", "--arm", "heavy");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(Files.readAllLines(trial.resolve("heavy/seed-7").resolve(RunFolder.STATS))).hasSize(3);
        assertThat(trial.resolve("base")).doesNotExist();
        assertThat(Files.readString(trial.resolve("heavy/seed-7").resolve(RunFolder.SETTINGS)))
                .contains("seed=7\n").contains("gravity=100.0\n");
    }

    @Test
    void aFolderHoldingARunOfOtherSettingsIsRefusedBeforeAnythingRuns() throws Exception {
        Path other = temp.resolve("other");
        var first = GeneticReanimation.run("experiment", file.toString(), "--out", other.toString(), "--seeds", "1",
                "--generations", "2");
        assertThat(first.exitCode()).as(first.err()).isZero();

        var result = GeneticReanimation.run("experiment", file.toString(), "--out", other.toString(), "--seeds", "1-2");

        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).startsWith(other.resolve("base/seed-1").resolve(RunFolder.SETTINGS)
                + ": holds a run of other settings than arm 'base' with seed 1");
        assertThat(other.resolve("base/seed-2")).doesNotExist();
    }

    @Test
    void theReportGivesEachArmsFinalBestsTheirStatisticsAndGaits() throws Exception {
        Path report = copyOfTheExperiment(temp.resolve("report"));

        var result = GeneticReanimation.run("experiment", file.toString(), "--out", report.toString(), "--report");

        assertThat(result.exitCode()).as(result.err()).isZero();
        List<String> runs = Files.readAllLines(report.resolve("runs.csv"));
        assertThat(runs).hasSize(1 + ARMS.length * SEEDS.length);
        assertThat(runs.get(0)).isEqualTo("arm,seed,generations,final_best,final_mean,failed_worms,gait");
        double[][] finals = new double[ARMS.length][SEEDS.length];
        for (int a = 0; a < ARMS.length; a++) {
            for (int s = 0; s < SEEDS.length; s++) {
                Path stats = report.resolve(ARMS[a]).resolve("seed-" + SEEDS[s]).resolve(RunFolder.STATS);
                List<String> lines = Files.readAllLines(stats);
                finals[a][s] = Double.parseDouble(lines.get(lines.size() - 1).split(",")[3]);
                String[] row = runs.get(1 + a * SEEDS.length + s).split(",");
                assertThat(row[0]).isEqualTo(ARMS[a]);
                assertThat(Double.parseDouble(row[3])).as("final best of " + stats).isEqualTo(finals[a][s]);
                assertThat(row[6]).isIn(net.geneticreanimation.sim.Gait.NAMES.toArray());
            }
        }
        List<String> summary = Files.readAllLines(report.resolve("summary.csv"));
        String[] heavy = summary.get(2).split(",", -1);
        assertThat(heavy[0]).isEqualTo("heavy");
        // Two runs: the median is their mean; min and max are theirs.
        assertThat(Double.parseDouble(heavy[3])).isEqualTo((finals[1][0] + finals[1][1]) / 2);
        assertThat(Double.parseDouble(heavy[6])).isEqualTo(Math.min(finals[1][0], finals[1][1]));
        assertThat(Double.parseDouble(heavy[11])).as("A").isEqualTo(
                net.geneticreanimation.experiment.Statistics.varghaDelaneyA(finals[1], finals[0]));
        assertThat(Files.readString(report.resolve("report.md"))).contains("| heavy | gravity=100 | 2 of 2 |")
                .contains("![best fitness per generation](best-fitness.png)");
        java.awt.image.BufferedImage chart = javax.imageio.ImageIO.read(report.resolve("best-fitness.png").toFile());
        assertThat(chart.getWidth()).isEqualTo(ExperimentReportWriter.CHART_WIDTH);
        assertThat(net.geneticreanimation.testing.Pixels.count(chart, net.geneticreanimation.render.Palette.series(1), 0))
                .as("the second arm's median line").isGreaterThan(50);
    }

    @Test
    void theReportCountsWalkingAndHoppingOnlyWhenAnArmsBodyHasFeet() throws Exception {
        Path worms = copyOfTheExperiment(temp.resolve("worms"));
        assertThat(GeneticReanimation.run("experiment", file.toString(), "--out", worms.toString(), "--report")
                .exitCode()).isZero();
        assertThat(Files.readAllLines(worms.resolve("summary.csv")).get(0))
                .endsWith(",vargha_delaney_a,rolling,hop_rolling,leaping,peristaltic,crawling,twitching,failed");

        Path legged = Files.writeString(temp.resolve("legged.properties"), """
                seeds = 1
                generations = 1
                lifespan = 400
                population = 4

                [worm]

                [stool]
                body = stool: part torso 40 10 -300 120; part leg-1 6 18 -315 144; part leg-2 6 18 -285 144; \
                joint hip-1 torso leg-1 -315 130; joint hip-2 torso leg-2 -285 130; track torso
                """);
        Path out = temp.resolve("legged");
        var result = GeneticReanimation.run("experiment", legged.toString(), "--out", out.toString(), "--jobs", "1");
        assertThat(result.exitCode()).as(result.err()).isZero();
        result = GeneticReanimation.run("experiment", legged.toString(), "--out", out.toString(), "--report");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(Files.readAllLines(out.resolve("summary.csv")).get(0))
                .endsWith(",vargha_delaney_a,rolling,hop_rolling,leaping,walking,hopping,peristaltic,crawling,twitching,failed");
        assertThat(Files.readString(out.resolve("report.md")))
                .contains("| arm | rolling | hop-rolling | leaping | walking | hopping | peristaltic | crawling | twitching | failed |");
    }

    @Test
    void aComparisonTestsTheArmsItNamesAgainstItsFirstAndLeavesTheMainReportAlone() throws Exception {
        Path report = copyOfTheExperiment(temp.resolve("compared"));

        var result = GeneticReanimation.run("experiment", file.toString(), "--out", report.toString(), "--report",
                "--compare", "heavy,base");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(report.resolve("report.md")).doesNotExist();
        Path compared = report.resolve("compare-heavy+base");
        List<String> summary = Files.readAllLines(compared.resolve("summary.csv"));
        assertThat(summary).hasSize(3);
        assertThat(summary.get(1)).startsWith("heavy,");
        String[] base = summary.get(2).split(",", -1);
        assertThat(base[0]).isEqualTo("base");
        double[][] finals = new double[ARMS.length][SEEDS.length];
        for (int a = 0; a < ARMS.length; a++) {
            for (int s = 0; s < SEEDS.length; s++) {
                List<String> lines = Files.readAllLines(report.resolve(ARMS[a]).resolve("seed-" + SEEDS[s])
                        .resolve(RunFolder.STATS));
                finals[a][s] = Double.parseDouble(lines.get(lines.size() - 1).split(",")[3]);
            }
        }
        // base against heavy now, the mirror of the main report's heavy against base.
        assertThat(Double.parseDouble(base[11])).as("A").isEqualTo(
                net.geneticreanimation.experiment.Statistics.varghaDelaneyA(finals[0], finals[1]));
        assertThat(Files.readString(compared.resolve("report.md"))).contains("## Each arm against heavy");
    }

    @Test
    void aComparisonOfUnknownOrTooFewArmsIsRefused() {
        String[][] cases = {
                {"base,bogus", "--compare: " + file + " has no arm 'bogus'"},
                {"base", "--compare needs at least two arms"},
                {"base,base", "--compare names 'base' twice"},
        };
        for (String[] c : cases) {
            var result = GeneticReanimation.run("experiment", file.toString(), "--out", uninterrupted.toString(),
                    "--report", "--compare", c[0]);
            assertThat(result.exitCode()).as(c[0]).isEqualTo(ExitCode.USAGE);
            assertThat(result.err()).as(c[0]).contains(c[1]).doesNotContain("Exception");
        }
        var withoutReport = GeneticReanimation.run("experiment", file.toString(), "--out", temp.toString(),
                "--compare", "base,heavy");
        assertThat(withoutReport.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(withoutReport.err()).contains("--compare needs --report");
    }

    @Test
    void aReportOfAnExperimentWithNothingFinishedSaysSo() throws Exception {
        Path empty = Files.createDirectories(temp.resolve("empty"));
        var result = GeneticReanimation.run("experiment", file.toString(), "--out", empty.toString(), "--report");
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err()).isEqualTo(empty + ": no run of " + file + " has finished yet" + System.lineSeparator());
    }

    @Test
    void aBadExperimentFileIsRefusedInOneLineWithFileAndLineAndNothingWritten() throws Exception {
        // Each mistake's wording: experiment.ExperimentFileTest; here the whole path, exit 2, one line, no folder.
        String[][] cases = {
                {"seeds = 1-2\n[a]\ngravty = 100\n", ":3: unknown setting 'gravty'"},
                {"seeds = 1-2\n[a]\ngravity = 100000\n", ":3: "},
                {"[a]\n", ": sets no seeds"}};
        for (String[] bad : cases) {
            Path badFile = Files.writeString(temp.resolve("bad.properties"), bad[0], StandardCharsets.UTF_8);
            var result = GeneticReanimation.run("experiment", badFile.toString(), "--out", temp.resolve("x").toString());
            assertThat(result.exitCode()).as(bad[0]).isEqualTo(ExitCode.USAGE);
            assertThat(result.err()).as(bad[0]).startsWith(badFile + bad[1]);
            assertThat(result.err().lines()).as(bad[0]).hasSize(1);
        }
        assertThat(temp.resolve("x")).doesNotExist();
    }
}
