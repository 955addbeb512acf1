package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.render.WorldPainter;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import net.geneticreanimation.testing.TestBodies;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The failing cases of the fourth hostile round (docs/history/reliability.md), each as the
 * round tried it: through the command line, on real files, with real runs. Outputs that
 * overwrote a body or settings file the command read; a body file called worm.body; an
 * experiment's relative body path; bodies far from the arena; compare-original comparing
 * anything; a genome path with a line break; a long plot title; soak inside a run folder; a
 * refused --out leaving folders; messages blaming a file nobody named; --save-body with --all;
 * compare-original outside the project; a file named like an inline body; gui --resume with a
 * bad --show; a GIF too small for its body.
 */
class HostileRoundFourTest {
    private static final String[] SMALL = {"--generations", "2", "--population", "4", "--lifespan", "100", "--seed", "1"};

    @TempDir
    static Path dir;
    private static Path wormRun;
    private static String wormText;
    /** A body file and a settings file naming it, new for each test: what the outputs must leave alone. */
    private Path bodyFile;
    private Path settingsFile;

    @BeforeAll
    static void aSmallRun() throws IOException {
        wormRun = SmallRuns.evolve(SMALL).into(dir.resolve("worm-run"));
        wormText = Files.readString(Path.of("config", "bodies", "worm.body"));
    }

    @BeforeEach
    void aSettingsFileNamingABodyFile(@TempDir Path own) throws IOException {
        bodyFile = Files.writeString(own.resolve("b.body"), wormText);
        settingsFile = Files.writeString(own.resolve("c.properties"), "body=" + bodyFile.toAbsolutePath() + "\n");
    }

    private static void assertRefused(Result result, String contains) {
        assertThat(result.exitCode()).as(result.out() + result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).contains(contains).doesNotContain("\n").doesNotContain("Exception");
    }

    private static Path best() {
        return wormRun.resolve(RunFolder.bestFileName(1));
    }

    private static String[] small(String... more) {
        return GeneticReanimation.args("evolve", SMALL, more);
    }

    private static BodyDefinition bodyOf(Path run) throws InputFileException, InvalidSettingException {
        return ResumePoint.settings(run).blueprint().body();
    }

    // 1. Outputs never overwrite a body or settings file the command reads.

    @Test
    void p01aReplaySaveBodyOverTheBodyFileItsConfigNamesIsRefused() throws IOException {
        assertRefused(run("replay", best().toString(), "--config", settingsFile.toString(), "--headless",
                "--save-body", bodyFile.toString()), "is also an input of this command");
        assertThat(bodyFile).hasContent(wormText);
    }

    @Test
    void p01bReplayTraceOverTheBodyFileItsConfigNamesIsRefused() {
        assertRefused(run("replay", best().toString(), "--config", settingsFile.toString(), "--headless",
                "--trace", bodyFile.toString()), "is also an input of this command");
        assertThat(bodyFile).hasContent(wormText);
    }

    @Test
    void p01cReplayAllCsvOverTheBodyFileItsConfigNamesIsRefused() {
        assertRefused(run("replay", wormRun.resolve("generation-1.txt").toString(), "--config", settingsFile.toString(),
                "--headless", "--all", "--csv", bodyFile.toString()), "is also an input of this command");
        assertThat(bodyFile).hasContent(wormText);
    }

    @Test
    void p01dReplayGifOverTheBodyFileItsConfigNamesIsRefused() {
        assertRefused(run("replay", best().toString(), "--config", settingsFile.toString(), "--gif",
                bodyFile.toString()), "is also an input of this command");
        assertThat(bodyFile).hasContent(wormText);
    }

    @Test
    void p01eGuiScreenshotOverItsBodyFileIsRefused() {
        assertRefused(run("gui", "--body", bodyFile.toString(), "--screenshot", bodyFile.toString(),
                "--exit-when-done"), "is also an input of this command");
        assertThat(bodyFile).hasContent(wormText);
    }

    @Test
    void p01fGuiScreenshotOverItsConfigFileIsRefused() throws IOException {
        String before = Files.readString(settingsFile);
        assertRefused(run("gui", "--config", settingsFile.toString(), "--screenshot", settingsFile.toString(),
                "--exit-when-done"), "is also an input of this command");
        assertThat(settingsFile).hasContent(before);
    }

    @Test
    void p01gExperimentReportOverAnArmsBodyFileIsRefused() throws IOException {
        Path folder = Files.createDirectories(dir.resolve("p01g"));
        Path out = Files.createDirectories(folder.resolve("out"));
        Path body = Files.writeString(out.resolve("report.md"), wormText);
        Path experiment = Files.writeString(folder.resolve("e.properties"), "seeds = 1\ngenerations = 1\n"
                + "population = 4\nlifespan = 50\n[a]\nbody = " + body.toAbsolutePath() + "\n");
        Result ran = run("experiment", experiment.toString(), "--out", out.toString(), "--jobs", "1");
        assertThat(ran.exitCode()).as(ran.err()).isZero();

        assertRefused(run("experiment", experiment.toString(), "--out", out.toString(), "--report"),
                "is also an input of this command");
        assertThat(body).hasContent(wormText);
        assertThat(out.resolve("summary.csv")).doesNotExist();
    }

    // 2. A body file called worm.body is that body, not the built-in worm.

    private static Path wormBodyOf(int segments) throws IOException {
        Path folder = Files.createDirectories(dir.resolve("worm-" + segments));
        return Files.writeString(folder.resolve("worm.body"), BodyFile.format(BodyDefinition.chain(segments)));
    }

    @Test
    void p02aAWormBodyFileOfSevenPartsRunsWithSevenParts() throws Exception {
        Path run = dir.resolve("p02a");
        Result result = run(small("--body", wormBodyOf(7).toString(), "--out", run.toString()));

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(bodyOf(run).partCount()).isEqualTo(7);
    }

    @Test
    void p02bAWormBodyFileOfTwelvePartsRunsWithTwelveParts() throws Exception {
        Path run = dir.resolve("p02b");
        Result result = run(small("--body", wormBodyOf(12).toString(), "--out", run.toString()));

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(bodyOf(run).partCount()).isEqualTo(12);
    }

    @Test
    void p02cAWormBodyFileTakesNoSegments() throws IOException {
        Path run = dir.resolve("p02c");
        assertRefused(run(small("--body", wormBodyOf(7).toString(), "--segments", "9", "--out", run.toString())),
                "--segments: segments applies to body=worm only");
        assertThat(run).doesNotExist();
    }

    @Test
    void p02dAnExperimentArmsWormBodyFileRunsWithItsParts() throws Exception {
        Path folder = Files.createDirectories(dir.resolve("p02d"));
        Path experiment = Files.writeString(folder.resolve("e.properties"), "seeds = 1\ngenerations = 1\n"
                + "population = 4\nlifespan = 50\n[a]\nbody = " + wormBodyOf(7).toAbsolutePath() + "\n");
        Result result = run("experiment", experiment.toString(), "--out", folder.resolve("out").toString(), "--jobs", "1");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(bodyOf(folder.resolve("out").resolve("a").resolve("seed-1")).partCount()).isEqualTo(7);
    }

    @Test
    void p02eABodySavedAsWormBodyRunsAsSaved() throws Exception {
        Path sevenRun = SmallRuns.evolve(SMALL).and("--segments", "7").into(dir.resolve("p02e-seven"));
        Path saved = Files.createDirectories(dir.resolve("p02e")).resolve("worm.body");
        Result save = run("replay", sevenRun.resolve(RunFolder.bestFileName(1)).toString(), "--headless",
                "--save-body", saved.toString());
        assertThat(save.exitCode()).as(save.err()).isZero();

        Path run = dir.resolve("p02e-run");
        Result result = run(small("--body", saved.toString(), "--out", run.toString()));
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(bodyOf(run).partCount()).isEqualTo(7);
    }

    // 3. An experiment's relative body path is the experiment file's neighbour, wherever a task starts.

    @Test
    void p03aTaskStartedElsewhereRunsTheExperimentsOwnBody() throws Exception {
        Path folder = Files.createDirectories(dir.resolve("p03"));
        Files.writeString(folder.resolve("my.body"), TestBodies.THREE_PARTS);
        Path experiment = Files.writeString(folder.resolve("e.properties"), "seeds = 1\ngenerations = 1\n"
                + "population = 4\nlifespan = 50\n[a]\nbody = my.body\n");
        Path elsewhere = Files.createDirectories(dir.resolve("p03-elsewhere"));
        Files.writeString(elsewhere.resolve("my.body"), BodyFile.format(BodyDefinition.chain(4)));
        Path out = folder.resolve("out");
        Result tasks = run("experiment", experiment.toString(), "--out", out.toString(), "--tasks");
        assertThat(tasks.exitCode()).as(tasks.err()).isZero();
        assertThat(tasks.out()).contains(" --arm a --seeds 1 ");

        // The task's own words, run in another folder, as a cluster node would.
        Process task = new ProcessBuilder(GeneticReanimation.javaCommand("experiment",
                experiment.toAbsolutePath().toString(), "--out", out.toAbsolutePath().toString(), "--arm", "a",
                "--seeds", "1", "--jobs", "1")).directory(elsewhere.toFile()).redirectErrorStream(true)
                .redirectOutput(dir.resolve("p03.log").toFile()).start();
        assertThat(task.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(task.exitValue()).as(Files.readString(dir.resolve("p03.log"))).isZero();
        assertThat(bodyOf(out.resolve("a").resolve("seed-1")).partCount()).isEqualTo(3);
    }

    // 4. Bodies far from the arena are refused at the file, naming the arena's bounds.

    private static void assertFarBodyRefused(String name, String x, String y) throws IOException {
        double xv = Double.parseDouble(x);
        Path body = Files.writeString(Files.createDirectories(dir.resolve("far")).resolve(name + ".body"),
                "part a 20 10 " + x + " " + y + "\npart b 20 10 " + (xv + 30) + " " + y + "\njoint j a b "
                        + (xv + 15) + " " + y + "\ntrack b\n");
        Path run = dir.resolve("p04-" + name);
        assertRefused(run(small("--body", body.toString(), "--out", run.toString())), body + ":1: part a at x = ");
        Result again = run(small("--body", body.toString(), "--out", run.toString()));
        assertThat(again.err()).contains("lies outside the arena's start area: every part must lie within"
                + " x = -390..19610 px (the wall's face and right of it) and y = -9810..190 px");
        assertThat(run).doesNotExist();
    }

    @Test
    void p04aAPartAMillionPixelsAwayIsRefused() throws IOException {
        assertFarBodyRefused("million", "1000000", "170");
    }

    @Test
    void p04bAPartAtTenToTheFifteenIsRefused() throws IOException {
        assertFarBodyRefused("e15", "1e15", "170");
    }

    @Test
    void p04cAPartFarAboveTheGroundIsRefused() throws IOException {
        assertFarBodyRefused("high", "-300", "-1e300");
    }

    // 5. compare-original compares only what is comparable, each folder once, and checks what it reads.

    private static final String[] COMPARED = {"--generations", "3", "--population", "4", "--lifespan", "200"};

    private static Path compared(String name, String... more) {
        Path run = dir.resolve("p05-" + name);
        if (Files.exists(run)) {
            return run;
        }
        return SmallRuns.evolve(COMPARED).and(more).into(run);
    }

    private static Result compareOriginal(Path... folders) {
        List<String> args = new ArrayList<>(List.of("compare-original"));
        for (Path folder : folders) {
            args.add(folder.toString());
        }
        args.addAll(List.of("--generations", "0,2"));
        return run(args.toArray(String[]::new));
    }

    @Test
    void p05aARunOfAnotherBodyIsRefused() {
        assertRefused(compareOriginal(compared("quadruped", "--seed", "3", "--body", "quadruped"),
                compared("seed-1", "--seed", "1")), "is a run of body quadruped (9 parts); the 2009 program evolved"
                + " the 5-segment worm");
    }

    @Test
    void p05bRunsOfAnotherLifeSpanAreRefused() {
        assertRefused(compareOriginal(compared("seed-1", "--seed", "1"), compared("lifespan", "--seed", "3",
                "--lifespan", "150")), "its settings differ from those of " + dir.resolve("p05-seed-1")
                + " (lifespan=150 (200 there)); compare runs that differ in their seed only");
    }

    @Test
    void p05cRunsOfAnotherModelAreRefused() {
        assertRefused(compareOriginal(compared("seed-1", "--seed", "1"), compared("model1", "--seed", "3",
                "--model", "1")), "model=1 (3 there)");
    }

    @Test
    void p05dAnEvolveBodyRunIsRefused() {
        assertRefused(compareOriginal(compared("evolve-body", "--seed", "3", "--evolve-body", "true"),
                compared("seed-1", "--seed", "1")), "is a run of an evolving body");
    }

    @Test
    void p05eTheSameFolderTwiceIsRefused() {
        Path once = compared("seed-1", "--seed", "1");
        assertRefused(compareOriginal(once, dir.resolve("p05-seed-1").resolve("..").resolve("p05-seed-1")),
                "are the same run folder; name each run once");
    }

    @Test
    void p05fAStatisticsFileEditedByHandIsRefused() throws IOException {
        Path edited = Files.createDirectories(dir.resolve("p05-edited"));
        Path source = compared("seed-2", "--seed", "2");
        try (var files = Files.list(source)) {
            for (Path file : files.toList()) {
                if (!file.getFileName().toString().equals(RunFolder.LOCK)) {
                    Files.copy(file, edited.resolve(file.getFileName()));
                }
            }
        }
        List<String> lines = new ArrayList<>(Files.readAllLines(edited.resolve(RunFolder.STATS)));
        String[] last = lines.get(3).split(",");
        last[3] = "12345.0";
        lines.set(3, String.join(",", last));
        Files.write(edited.resolve(RunFolder.STATS), lines);

        assertRefused(compareOriginal(compared("seed-1", "--seed", "1"), edited), edited.resolve(RunFolder.STATS)
                + ":4: generation 2's best is 12345.0, but best-2.txt records ");
    }

    @Test
    void p05gItsFirstLineSaysWhatDiffersFromThe2009Program() {
        Result result = compareOriginal(compared("seed-1", "--seed", "1"), compared("seed-2", "--seed", "2"));

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out().lines().findFirst().orElseThrow()).contains("2 runs here against 24 seeds")
                .contains("their settings differ from the 2009 program's: ").contains("lifespan=200 (4000 in the 2009 program)")
                .contains("population=4 (10 in the 2009 program)").doesNotContain("model=");
    }

    // 6. --save-body writes a file it reads back, whatever the genome's path.

    @Test
    void p06aASavedBodyReadsBackWhenTheGenomesPathHoldsALineBreak() throws Exception {
        Path folder = Files.createDirectories(dir.resolve("line\nbreak"));
        Files.copy(best(), folder.resolve("best-1.txt"));
        Files.copy(wormRun.resolve(RunFolder.SETTINGS), folder.resolve(RunFolder.SETTINGS));
        Path saved = dir.resolve("p06.body");
        Result result = run("replay", folder.resolve("best-1.txt").toString(), "--headless", "--save-body",
                saved.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(BodyFile.read(saved).parts()).isEqualTo(BodyDefinition.WORM.parts());
    }

    // 7. A plot title is limited, and wrapped so that it never covers the chart.

    @Test
    void p07aATenThousandCharacterTitleIsRefusedAtOnce() {
        long start = System.nanoTime();
        Path out = dir.resolve("p07.png");
        assertRefused(run("plot", wormRun.toString(), "--out", out.toString(), "--title", "t".repeat(10_000)),
                "--title: at most 200 characters, was 10000");
        assertThat(System.nanoTime() - start).isLessThan(TimeUnit.SECONDS.toNanos(2));
        assertThat(out).doesNotExist();
    }

    @Test
    void p07bTheLongestTitleLeavesTheChartItsRoom() throws IOException {
        Path titled = dir.resolve("p07-titled.png");
        Path plain = dir.resolve("p07-plain.png");
        Result a = run("plot", wormRun.toString(), "--out", titled.toString(), "--width", "400", "--title",
                "words of a long title ".repeat(10).substring(0, 200));
        Result b = run("plot", wormRun.toString(), "--out", plain.toString(), "--width", "400", "--title", "short");
        assertThat(a.exitCode()).as(a.err()).isZero();
        assertThat(b.exitCode()).as(b.err()).isZero();

        // The plot's area begins where the title ends: count the rows above the first that differ.
        BufferedImage withTitle = ImageIO.read(titled.toFile());
        BufferedImage without = ImageIO.read(plain.toFile());
        int chartTop = firstRowOfDarkestFrame(without);
        int titledTop = firstRowOfDarkestFrame(withTitle);
        assertThat(titledTop - chartTop).as("rows the long title takes beyond a short one").isLessThan(40);
    }

    /** The first row in which the leftmost quarter holds a long horizontal run of one colour (the plot's top edge). */
    private static int firstRowOfDarkestFrame(BufferedImage image) {
        int background = image.getRGB(0, 0);
        for (int y = 0; y < image.getHeight(); y++) {
            int run = 0;
            for (int x = image.getWidth() / 4; x < image.getWidth() * 3 / 4; x++) {
                run = image.getRGB(x, y) != background && image.getRGB(x, y) == image.getRGB(x - 1, y) ? run + 1 : 0;
                if (run > image.getWidth() / 3) {
                    return y;
                }
            }
        }
        return image.getHeight();
    }

    // 8. soak never writes inside a run folder.

    @Test
    void p08aSoakIntoARunFolderIsRefused() {
        assertRefused(run("soak", "--dir", wormRun.toString(), "--generations", "2", "--pieces", "1", "--lifespan",
                "10", "--population", "4"), "is a run folder, which only its run writes");
        assertThat(wormRun.resolve("uninterrupted")).doesNotExist();
        assertThat(wormRun.resolve("in-pieces")).doesNotExist();
    }

    // 9. A refused --out leaves no folder behind.

    @Test
    void p09aANameTooLongLeavesNoFolders() {
        Path top = dir.resolve("p09a");
        Result result = run(small("--out", top.resolve("x").resolve("a".repeat(256)).toString()));
        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(top).doesNotExist();
    }

    @Test
    void p09bAPathTooDeepLeavesNoFolders() {
        Path top = dir.resolve("p09b");
        Path deep = top;
        // Just past the longest path the system takes (4096 bytes): every folder but the last can be made.
        while (deep.toAbsolutePath().toString().length() < 4100) {
            deep = deep.resolve("d".repeat(200));
        }
        Result result = run(small("--out", deep.toString()));
        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.USAGE);
        assertThat(top).doesNotExist();
    }

    // 10. A refusal that depends on two settings names the one the user set, and asks for what can be.

    @Test
    void p10aStrengthTimesGravityNamesTheGravityOption() {
        Path run = dir.resolve("p10a");
        Result result = run(small("--gravity", "1000", "--strength-scales-with-gravity", "true", "--out", run.toString()));
        assertRefused(result, "joint-strength x gravity / 10 must be in");
        assertThat(result.err()).startsWith("--").doesNotContain("default.properties");
    }

    @Test
    void p10bStrengthTimesGravityNamesTheSettingsFileLine() throws IOException {
        Path settings = Files.writeString(dir.resolve("p10b.properties"), "gravity=1000\nstrength-scales-with-gravity=true\n");
        Result result = run(small("--config", settings.toString(), "--out", dir.resolve("p10b").toString()));
        assertRefused(result, "joint-strength x gravity / 10 must be in");
        assertThat(result.err()).startsWith(settings + ":").doesNotContain("default.properties");
    }

    @Test
    void p10cTinyPartsAskForAnotherJointNotAnImpossibleStrength() throws IOException {
        Path body = Files.writeString(dir.resolve("tiny.body"), "part a 20 10 -300 170\npart b 1 1 -286 170\n"
                + "joint j a b -288 170\ntrack b\n");
        Result result = run(small("--body", body.toString(), "--joint", "original", "--out",
                dir.resolve("p10c").toString()));
        assertRefused(result, "so no joint-strength (at least 0.01) is gentle enough for it");
        assertThat(result.err()).startsWith("--body: ").contains("choose another joint");
    }

    // 11. --save-body with --all is refused, not ignored.

    @Test
    void p11aSaveBodyWithAllIsRefused() {
        Path saved = dir.resolve("p11.body");
        assertRefused(run("replay", wormRun.resolve("generation-1.txt").toString(), "--headless", "--all",
                "--save-body", saved.toString()), "--all needs --headless and takes neither --index, --gif, --trace"
                + " nor --save-body");
        assertThat(saved).doesNotExist();
    }

    // 12. compare-original finds the installation's reference/ from any folder.

    @Test
    void p12aCompareOriginalWorksOutsideTheProject() throws Exception {
        Path elsewhere = Files.createDirectories(dir.resolve("p12"));
        Path first = compared("seed-1", "--seed", "1").toAbsolutePath();
        Path second = compared("seed-2", "--seed", "2").toAbsolutePath();
        File log = dir.resolve("p12.log").toFile();
        Process process = new ProcessBuilder(GeneticReanimation.javaCommand("compare-original", first.toString(),
                second.toString(), "--generations", "0,2")).directory(elsewhere.toFile()).redirectErrorStream(true)
                .redirectOutput(log).start();
        assertThat(process.waitFor(120, TimeUnit.SECONDS)).isTrue();
        String printed = Files.readString(log.toPath());
        assertThat(process.exitValue()).as(printed).isZero();
        assertThat(printed).contains("2 runs here against 24 seeds of the 2009 program");
    }

    // 13. A file named like an inline body is a file.

    @Test
    void p13aAFileNamedLikeAnInlineBodyIsReadAsAFile() throws Exception {
        Path folder = Files.createDirectories(dir.resolve("p13"));
        Files.writeString(folder.resolve("colon: name.body"), TestBodies.THREE_PARTS);
        File log = dir.resolve("p13.log").toFile();
        Process process = new ProcessBuilder(GeneticReanimation.javaCommand(GeneticReanimation.args("evolve", SMALL,
                "--body", "colon: name.body", "--out", "run"))).directory(folder.toFile()).redirectErrorStream(true)
                .redirectOutput(log).start();
        assertThat(process.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(process.exitValue()).as(Files.readString(log.toPath(), StandardCharsets.UTF_8)).isZero();
        assertThat(bodyOf(folder.resolve("run")).partCount()).isEqualTo(3);
    }

    // 14. gui --resume of a finished run still checks --show.

    @Test
    void p14aResumeOfAFinishedRunRefusesABadShow() {
        assertRefused(run("gui", "--resume", wormRun.toString(), "--show", "nonsense"), "--show: no view 'nonsense'");
    }

    // 15. A GIF shows the whole of a body of large parts.

    @Test
    void p15aTheGifOfABodyOfLargePartsShowsTheGroundBelowIt() throws IOException {
        Path body = Files.writeString(dir.resolve("big.body"), "part a 300 300 -200 30\npart b 300 300 115 30\n"
                + "joint j a b -42.5 30\ntrack b\n");
        Path run = SmallRuns.evolve("--generations", "1", "--population", "4", "--lifespan", "30", "--seed", "1",
                "--body", body.toString()).into(dir.resolve("p15"));
        Path gif = dir.resolve("p15.gif");
        Result result = run("replay", run.resolve(RunFolder.bestFileName(0)).toString(), "--gif", gif.toString());
        assertThat(result.exitCode()).as(result.err()).isZero();

        BufferedImage first = ImageIO.read(gif.toFile());
        int bottom = first.getHeight() - 1;
        int ground = 0;
        for (int x = 0; x < first.getWidth(); x++) {
            if (close(first.getRGB(x, bottom), WorldPainter.GROUND_FILL.getRGB())) {
                ground++;
            }
        }
        assertThat(ground).as("pixels of ground in the bottom row of the first frame").isGreaterThan(first.getWidth() / 2);
    }

    private static boolean close(int rgb, int other) {
        for (int shift = 0; shift <= 16; shift += 8) {
            if (Math.abs(((rgb >> shift) & 0xff) - ((other >> shift) & 0xff)) > 3) {
                return false;
            }
        }
        return true;
    }
}
