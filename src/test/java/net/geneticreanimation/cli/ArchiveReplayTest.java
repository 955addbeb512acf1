package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.search.NoveltyArchive;
import net.geneticreanimation.sim.Gait;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code replay} of a MAP-Elites run's {@code archive-<g>.txt}: every elite listed fittest first and
 * checked (fitness and descriptors), one picked by index or cell, a broken archive refused in one line.
 */
class ArchiveReplayTest {
    @TempDir
    static Path shared;
    @TempDir
    Path temp;
    private static Path run;
    private static Path archive;
    private static EliteMap map;

    @BeforeAll
    static void aSmallMapElitesRun() throws Exception {
        run = SmallRuns.evolve("--algorithm", "map-elites", "--seed", "6", "--population", "10", "--generations", "3",
                "--lifespan", "800", "--threads", "2").into(shared.resolve("map"));
        archive = run.resolve(RunFolder.archiveFileName(2));
        map = EliteMap.read(archive);
        assertThat(map.elites()).hasSizeGreaterThan(2);
    }

    @Test
    void allListsEveryEliteFittestFirstWithItsCellAndDescriptorsAndChecksThemExactly() throws Exception {
        Path csv = temp.resolve("elites.csv");

        Result result = run("replay", archive.toString(), "--headless", "--all", "--check", "--csv", csv.toString());

        assertThat(result.exitCode()).as(result.out() + result.err()).isZero();
        List<String> lines = Files.readAllLines(csv);
        List<String> descriptors = map.descriptors();
        String header = ReplayCommand.ALL_HEADER.strip();
        for (String d : descriptors) {
            header += ",descriptor_" + d;
        }
        for (String d : descriptors) {
            header += ",recorded_descriptor_" + d;
        }
        for (String d : descriptors) {
            header += ",cell_" + d;
        }
        assertThat(lines.get(0)).isEqualTo(header);
        List<EliteMap.Elite> elites = map.elites();
        List<Integer> expectedOrder = new ArrayList<>();
        for (int i = 0; i < elites.size(); i++) {
            expectedOrder.add(i);
        }
        expectedOrder.sort(Comparator.comparingDouble((Integer i) -> -elites.get(i).fitness()).thenComparing(i -> i));
        assertThat(lines).hasSize(1 + elites.size());
        int columns = header.split(",").length;
        int d = descriptors.size();
        for (int k = 0; k < elites.size(); k++) {
            String[] fields = lines.get(k + 1).split(",");
            assertThat(fields).hasSize(columns);
            int index = Integer.parseInt(fields[1]);
            assertThat(index).as("line %d", k + 1).isEqualTo(expectedOrder.get(k));
            EliteMap.Elite elite = elites.get(index);
            assertThat(Double.parseDouble(fields[2])).isEqualTo(elite.fitness());
            assertThat(fields[3]).as("recomputed equals recorded").isEqualTo(fields[2]);
            assertThat(fields[5]).isIn(Gait.NAMES.toArray());
            for (int i = 0; i < d; i++) {
                assertThat(Double.parseDouble(fields[columns - 3 * d + i])).as("recomputed descriptor")
                        .isEqualTo(elite.values()[i]);
                assertThat(Double.parseDouble(fields[columns - 2 * d + i])).isEqualTo(elite.values()[i]);
                assertThat(Integer.parseInt(fields[columns - d + i])).isEqualTo(elite.cell()[i]);
            }
        }
        assertThat(result.out()).contains(archive + ": " + elites.size() + " elites of a map of " + map.cells()
                        + " cells, fittest first (settings: " + run.resolve(RunFolder.SETTINGS))
                .contains(elites.size() + " worms, 0 failed")
                .contains("every recomputed fitness and descriptor value matches the recorded one exactly");
    }

    @Test
    void checkNamesTheFirstEliteWhoseFitnessOrDescriptorDiffers() throws Exception {
        List<EliteMap.Elite> elites = map.elites();
        int fittest = fittest();
        Path folder = copyOfTheRun("altered");
        List<String> lines = new ArrayList<>(Files.readAllLines(archive));
        int first = lines.size() - elites.size() - (lines.get(lines.size() - 1).isEmpty() ? 1 : 0);
        // The fittest elite's fitness one ulp higher: still the fittest, no longer what it replays to.
        String[] tokens = lines.get(first + fittest).split(" ");
        int d = map.descriptors().size();
        double recorded = Math.nextUp(elites.get(fittest).fitness());
        tokens[d] = Double.toString(recorded);
        lines.set(first + fittest, String.join(" ", tokens));
        Path altered = folder.resolve(archive.getFileName());
        Files.write(altered, lines, StandardCharsets.UTF_8);

        Result result = run("replay", altered.toString(), "--headless", "--all", "--check");

        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.FAILURE);
        assertThat(result.err()).contains("MISMATCH: 1 of " + elites.size() + " elites differ from the archive; the first, #"
                + fittest + " (cell " + cellText(elites.get(fittest)) + "): fitness " + elites.get(fittest).fitness()
                + ", recorded " + recorded);

        // Its descriptor one ulp off instead (still in its cell), its fitness as recorded.
        tokens[d] = Double.toString(elites.get(fittest).fitness());
        double value = elites.get(fittest).values()[0];
        double off = value == 0 ? Math.nextUp(value) : Math.nextDown(value);
        tokens[d + 1] = Double.toString(off);
        lines.set(first + fittest, String.join(" ", tokens));
        Files.write(altered, lines, StandardCharsets.UTF_8);
        assertThat(EliteMap.read(altered).elites().get(fittest).values()[0]).isEqualTo(off);

        result = run("replay", altered.toString(), "--headless", "--all", "--check");

        assertThat(result.exitCode()).as(result.err()).isEqualTo(ExitCode.FAILURE);
        assertThat(result.err()).contains("the first, #" + fittest + " (cell " + cellText(elites.get(fittest))
                + "): descriptor " + map.descriptors().get(0) + " " + value + ", recorded " + off);
    }

    @Test
    void oneEliteIsPickedAsAPopulationFileIndividualIs() {
        int fittest = fittest();
        Result result = run("replay", archive.toString(), "--headless", "--check");
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains(archive + " #" + fittest + " (settings: " + run.resolve(RunFolder.SETTINGS))
                .contains("recorded fitness:   " + map.elites().get(fittest).fitness()).contains("exact match");

        int other = fittest == 0 ? 1 : 0;
        EliteMap.Elite elite = map.elites().get(other);
        result = run("replay", archive.toString(), "--cell", cellText(elite), "--headless", "--check");
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains(archive + " #" + other + " ").contains("exact match");

        result = run("replay", archive.toString(), "--index", Integer.toString(other), "--headless", "--check");
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains(archive + " #" + other + " ")
                .contains("recorded fitness:   " + elite.fitness()).contains("exact match");
    }

    @Test
    void aGifOfTheEliteOfACell() throws Exception {
        EliteMap.Elite elite = map.elites().get(fittest());
        Path gif = temp.resolve("elite.gif");

        Result result = run("replay", archive.toString(), "--cell", cellText(elite), "--gif", gif.toString(), "--check");

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(result.out()).contains("exact match");
        byte[] bytes = Files.readAllBytes(gif);
        assertThat(new String(bytes, 0, 6, StandardCharsets.US_ASCII)).isEqualTo("GIF89a");
    }

    @Test
    void badPicksAreRefusedInOneLine() throws Exception {
        EliteMap.Elite elite = map.elites().get(0);
        int[] empty = emptyCell();
        String emptyText = Arrays.stream(empty).mapToObj(Integer::toString).reduce((a, b) -> a + "," + b).orElseThrow();
        String usage = " (see 'genetic-reanimation replay --help')";
        Path unmade = temp.resolve("none.csv");
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation replay: --cell " + emptyText + ": that cell of "
                + archive + " holds no elite ('replay " + archive + " --headless --all' lists its " + map.elites().size()
                + ")" + usage, unmade, "replay", archive.toString(), "--cell", emptyText, "--headless");
        int[] resolution = map.resolution();
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation replay: --cell must be one index per descriptor"
                + " of the map (" + String.join(",", map.descriptors()) + "), each in 0.." + (resolution[0] - 1)
                + ", 0.." + (resolution[1] - 1) + ", was '" + resolution[0] + ",0'" + usage, unmade,
                "replay", archive.toString(), "--cell", resolution[0] + ",0", "--headless");
        GeneticReanimation.assertRefusedInOneLine(archive + ": has " + map.elites().size() + " elites; index "
                + map.elites().size() + " is outside 0.." + (map.elites().size() - 1), unmade,
                "replay", archive.toString(), "--index", Integer.toString(map.elites().size()), "--headless");
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation replay: --index and --cell both pick an"
                + " individual; give one" + usage, unmade, "replay", archive.toString(), "--index", "0", "--cell",
                cellText(elite), "--headless");
        Path population = run.resolve(RunFolder.generationFileName(2));
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation replay: --cell picks an elite of a MAP-Elites"
                + " archive (archive-<g>.txt); " + population + " is not one (give --index)" + usage, unmade,
                "replay", population.toString(), "--cell", cellText(elite), "--headless");
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation replay: --all takes no --cell: it lists every"
                + " elite" + usage, unmade, "replay", archive.toString(), "--cell", cellText(elite), "--headless", "--all");
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation replay: --all lists a search's archive on its"
                + " own; give it as the only FILE" + usage, unmade, "replay", archive.toString(), population.toString(),
                "--headless", "--all", "--csv", unmade.toString());
    }

    @Test
    void aTruncatedOrMalformedArchiveIsRefusedInOneLineNamingItsLine() throws Exception {
        Path folder = copyOfTheRun("broken");
        List<String> lines = new ArrayList<>(Files.readAllLines(archive));
        while (lines.get(lines.size() - 1).isEmpty()) {
            lines.remove(lines.size() - 1);
        }
        Path csv = temp.resolve("out.csv");
        // Cut off in the middle of its last elite, as a copy that did not finish leaves it.
        Path truncated = folder.resolve("archive-truncated.txt");
        String text = String.join("\n", lines);
        Files.writeString(truncated, text.substring(0, text.length() - 20), StandardCharsets.UTF_8);
        int last = lines.size();
        int genes = map.elites().get(0).genome().length();
        int d = map.descriptors().size();
        Result result = run("replay", truncated.toString(), "--headless", "--all", "--check", "--csv", csv.toString());
        assertThat(result.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(result.err().strip()).startsWith(truncated + ":" + last + ": an elite has " + d + " cell indices,"
                + " a fitness, " + d + " descriptor values and " + genes + " genes: " + (2 * d + 1 + genes)
                + " numbers, not ").doesNotContain("\n");
        assertThat(csv).doesNotExist();

        // Its last elite's line gone.
        Path short_ = folder.resolve("archive-short.txt");
        Files.write(short_, lines.subList(0, last - 1), StandardCharsets.UTF_8);
        GeneticReanimation.assertRefusedInOneLine(short_ + ":" + last + ": missing: the file says " + map.elites().size()
                + " elites and holds " + (map.elites().size() - 1), csv,
                "replay", short_.toString(), "--headless", "--all", "--csv", csv.toString());

        // A word where a fitness should be.
        List<String> garbled = new ArrayList<>(lines);
        int line = last - map.elites().size() + 1;
        String[] tokens = garbled.get(line - 1).split(" ");
        tokens[d] = "fast";
        garbled.set(line - 1, String.join(" ", tokens));
        Path bad = folder.resolve("archive-bad.txt");
        Files.write(bad, garbled, StandardCharsets.UTF_8);
        GeneticReanimation.assertRefusedInOneLine(bad + ":" + line + ": not a number: \"fast\"", csv,
                "replay", bad.toString(), "--headless");

        // An archive whose genomes are not of the run's length.
        List<String> settings = Files.readAllLines(folder.resolve(RunFolder.SETTINGS)).stream()
                .map(s -> s.startsWith("segments=") ? "segments=6" : s).toList();
        Files.write(folder.resolve(RunFolder.SETTINGS), settings, StandardCharsets.UTF_8);
        Path other = folder.resolve(archive.getFileName());
        Result wrong = run("replay", other.toString(), "--headless", "--all");
        assertThat(wrong.exitCode()).isEqualTo(ExitCode.USAGE);
        assertThat(wrong.err().strip()).startsWith(other + ":8: holds genomes of " + genes + " genes; the settings read"
                + " with it (" + folder.resolve(RunFolder.SETTINGS)).doesNotContain("\n");
    }

    @Test
    void aNoveltyArchiveIsListedAndCheckedTooAndHasNoCells() throws Exception {
        Path novelty = SmallRuns.evolve("--algorithm", "novelty", "--seed", "6", "--population", "8", "--generations",
                "2", "--lifespan", "800", "--threads", "2").into(temp.resolve("novelty"));
        Path file = novelty.resolve(RunFolder.archiveFileName(1));
        NoveltyArchive archive = NoveltyArchive.read(file);
        assertThat(archive.members()).isNotEmpty();
        Path csv = temp.resolve("members.csv");

        Result result = run("replay", file.toString(), "--headless", "--all", "--check", "--csv", csv.toString());

        assertThat(result.exitCode()).as(result.out() + result.err()).isZero();
        List<String> lines = Files.readAllLines(csv);
        assertThat(lines).hasSize(1 + archive.members().size());
        assertThat(lines.get(0)).endsWith(",recorded_descriptor_" + String.join(",recorded_descriptor_",
                archive.descriptors())).doesNotContain("cell_");
        double previous = Double.POSITIVE_INFINITY;
        for (String line : lines.subList(1, lines.size())) {
            String[] fields = line.split(",");
            NoveltyArchive.Member member = archive.members().get(Integer.parseInt(fields[1]));
            assertThat(Double.parseDouble(fields[2])).isEqualTo(member.fitness()).isLessThanOrEqualTo(previous);
            previous = member.fitness();
        }
        assertThat(result.out()).contains(file + ": " + archive.members().size() + " members, fittest first")
                .contains("every recomputed fitness and descriptor value matches the recorded one exactly");
        GeneticReanimation.assertRefusedInOneLine("genetic-reanimation replay: --cell picks an elite of a MAP-Elites"
                + " archive; " + file + " is a novelty archive (give --index) (see 'genetic-reanimation replay --help')",
                temp.resolve("none"), "replay", file.toString(), "--cell", "0,0", "--headless");
    }

    @Test
    void anArchiveOfARunWhoseTerrainVariesIsRefusedSinceItDoesNotSayInWhichWorld() throws Exception {
        Path folder = copyOfTheRun("varies");
        List<String> settings = Files.readAllLines(folder.resolve(RunFolder.SETTINGS)).stream()
                .map(s -> s.startsWith("terrain=") ? "terrain=hills" : s.startsWith("terrain-varies=")
                        ? "terrain-varies=generation" : s).toList();
        Files.write(folder.resolve(RunFolder.SETTINGS), settings, StandardCharsets.UTF_8);
        Path file = folder.resolve(archive.getFileName());
        GeneticReanimation.assertRefusedInOneLine(file + ": is the archive of a run whose terrain varies by"
                + " generation, and does not say in which generation's world each life was scored: replay it from its"
                + " generation file (the window's map of behaviours finds it)", temp.resolve("none"),
                "replay", file.toString(), "--headless", "--all");
    }

    @Test
    void anArchiveOfARunWhoseFollowTargetsVaryIsRefusedSinceItDoesNotSayInWhichWorld() throws Exception {
        Path folder = copyOfTheRun("follow-varies");
        List<String> settings = Files.readAllLines(folder.resolve(RunFolder.SETTINGS)).stream()
                .map(s -> s.startsWith("task=") ? "task=follow" : s.startsWith("follow-varies=")
                        ? "follow-varies=generation" : s).toList();
        Files.write(folder.resolve(RunFolder.SETTINGS), settings, StandardCharsets.UTF_8);
        Path file = folder.resolve(archive.getFileName());
        GeneticReanimation.assertRefusedInOneLine(file + ": is the archive of a run whose follow targets vary by"
                + " generation, and does not say in which generation's world each life was scored: replay it from its"
                + " generation file (the window's map of behaviours finds it)", temp.resolve("none"),
                "replay", file.toString(), "--headless", "--all");
    }

    /** A folder holding the run's settings and its last archive. */
    private Path copyOfTheRun(String name) throws Exception {
        Path folder = Files.createDirectories(temp.resolve(name));
        Files.copy(run.resolve(RunFolder.SETTINGS), folder.resolve(RunFolder.SETTINGS));
        Files.copy(archive, folder.resolve(archive.getFileName()));
        return folder;
    }

    /** The fittest elite's place in the file (the first of equals). */
    private static int fittest() {
        List<EliteMap.Elite> elites = map.elites();
        int best = 0;
        for (int i = 1; i < elites.size(); i++) {
            if (elites.get(i).fitness() > elites.get(best).fitness()) {
                best = i;
            }
        }
        return best;
    }

    private static String cellText(EliteMap.Elite elite) {
        return Arrays.stream(elite.cell()).mapToObj(Integer::toString).reduce((a, b) -> a + "," + b).orElseThrow();
    }

    private static int[] emptyCell() {
        int[] resolution = map.resolution();
        for (int i = 0; i < resolution[0]; i++) {
            for (int j = 0; j < resolution[1]; j++) {
                if (map.at(i, j).isEmpty()) {
                    return new int[] {i, j};
                }
            }
        }
        throw new AssertionError("the map is full");
    }
}
