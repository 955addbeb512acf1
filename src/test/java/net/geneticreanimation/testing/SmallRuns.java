package net.geneticreanimation.testing;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Properties;
import java.util.function.UnaryOperator;
import java.util.stream.Stream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.run.RunStart;
import org.junit.jupiter.api.extension.AfterAllCallback;
import org.junit.jupiter.api.extension.BeforeAllCallback;
import org.junit.jupiter.api.extension.ExtensionContext;

/**
 * Short real runs (small population, short life span) for tests that need a run folder: the one
 * fixture for "an evolved run". {@link #run} evolves a {@link RunConfig} through the API, written
 * as version {@value #VERSION}; {@link #evolve} is the real {@code evolve} command, for tests
 * that need its folder byte for byte or start it as a process of its own. Thread-safe (holds
 * nothing).
 */
public final class SmallRuns {
    public static final String VERSION = "test";

    private SmallRuns() {
    }

    /** The {@code evolve} command with {@code options} (e.g. "--seed", "4"), to run by {@link Evolve#into}. */
    public static Evolve evolve(String... options) {
        return new Evolve(List.of(options));
    }

    /**
     * The command line {@code evolve OPTIONS --out FOLDER}. Later options win over earlier ones,
     * as on the command line, so a test can vary one setting of its shared ones.
     */
    public record Evolve(List<String> options) {
        public Evolve {
            options = List.copyOf(options);
        }

        /** These options, then {@code more}. */
        public Evolve and(String... more) {
            List<String> all = new ArrayList<>(options);
            all.addAll(List.of(more));
            return new Evolve(all);
        }

        /** The arguments {@code evolve OPTIONS --out out}, for {@link GeneticReanimation#start} or a run expected to fail. */
        public String[] args(Path out) {
            return GeneticReanimation.args("evolve", options.toArray(String[]::new), "--out", out.toString());
        }

        /** This run, evolved once for a test class by the real command: see {@link Evolved}. */
        public Evolved evolved() {
            return new Evolved(this::into);
        }

        /** Evolves into the new folder {@code out} in this JVM; the run must succeed (its error output shown if not). */
        public Path into(Path out) {
            GeneticReanimation.Result result = GeneticReanimation.run(args(out));
            assertThat(result.exitCode()).as("evolve %s: %s", String.join(" ", options), result.err()).isZero();
            return out;
        }

        /**
         * This run of {@code generations} generations, started as a process of its own in {@code work}'s
         * "killed" folder, killed with SIGKILL once generation {@code killedAfter} is written and resumed on
         * 2 threads, ends byte for byte as the same run uninterrupted (evolved into {@code work}'s "whole").
         */
        public void assertKilledAndResumedIsUninterrupted(int generations, int killedAfter, Path work) throws Exception {
            Evolve run = and("--generations", Integer.toString(generations));
            Path whole = run.into(work.resolve("whole"));
            Path folder = Files.createDirectories(work.resolve("killed"));
            killAfter(GeneticReanimation.start(work.resolve("logs"), run.args(folder)), folder, killedAfter, generations);

            GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", folder.toString(),
                    "--threads", "2");

            assertThat(resumed.exitCode()).as(resumed.err()).isZero();
            Folders.assertIdentical(folder, whole);
        }
    }

    /**
     * Waits until {@code process}, evolving {@code generations} generations into {@code folder}, has
     * written generation {@code g}, then kills it with SIGKILL, before its run could end.
     */
    public static void killAfter(Process process, Path folder, int g, int generations) throws Exception {
        assertThat(GeneticReanimation.awaitFile(folder, RunFolder.generationFileName(g), process::isAlive))
                .as("%s: generation %d written before the process ended", folder, g).isTrue();
        process.destroyForcibly();
        assertThat(process.waitFor()).as("exit status of a killed JVM").isEqualTo(128 + 9);
        assertThat(folder.resolve(RunFolder.bestFileName(generations - 1))).as("killed before the end").doesNotExist();
    }

    /** The built-in settings with a small population and a short life span. */
    public static RunConfig config(int generations, int population, int lifespan, long seed) {
        RunConfig defaults = RunConfig.defaults();
        return new RunConfig(generations, seed, lifespan,
                defaults.ga().toBuilder().populationSize(population).mutationRate(0.2).build(),
                defaults.physics(), Blueprint.ORIGINAL);
    }

    /** Runs {@code config} from start to end into a new folder {@code directory}. */
    public static Path run(RunConfig config, Path directory) {
        return run(config, directory, null);
    }

    /** Runs {@code config} from {@code start} (null: random) into a new folder {@code directory}. */
    public static Path run(RunConfig config, Path directory, List<Genome> start) {
        try {
            String startText = start == null ? null
                    : PopulationFile.format(start.stream().map(g -> new Individual(g, Score.of(0))).toList());
            RunFolder folder = RunFolder.create(directory, config, VERSION, startText);
            new EvolutionRun(RunStart.fresh(config, folder, start), 1).evolve(new EvolutionRun.Observer() {
            });
            return directory;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InputFileException e) {
            throw new IllegalStateException("a new run reads no run files", e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    /**
     * The built-in settings with {@code settings} changed, each {@code key=value} as a settings
     * file writes it (say {@code "body=quadruped"}), checked as {@code evolve} checks them: the
     * settings an {@code evolve --key value ...} would run, for {@link #run} to evolve through the API.
     */
    public static RunConfig settings(String... settings) {
        SettingValues values = SettingsFile.defaults();
        for (String line : settings) {
            int equals = line.indexOf('=');
            Setting<?> setting = Setting.ofKey(line.substring(0, equals))
                    .orElseThrow(() -> new IllegalArgumentException("no setting " + line));
            values = values.with(setting, line.substring(equals + 1), "test");
        }
        try {
            return RunConfig.from(values);
        } catch (InvalidSettingException e) {
            throw new IllegalArgumentException(String.join(" ", settings) + ": " + e.getMessage(), e);
        }
    }

    /** {@code config}, evolved once for a test class through the API: see {@link Evolved}. */
    public static Evolved evolved(RunConfig config) {
        return new Evolved(folder -> run(config, folder));
    }

    /**
     * The one fixture for a test class that needs a complete run and copies of it as a stop leaves
     * it: registered as {@code @RegisterExtension static final SmallRuns.Evolved RUN = ...}, it
     * evolves the run once before the class's tests, into a folder of its own that it removes after
     * them. A resumed copy must end as {@link #folder()}, byte for byte ({@link #assertResumedTo}).
     */
    public static final class Evolved implements BeforeAllCallback, AfterAllCallback {
        private final UnaryOperator<Path> evolve;
        private Path root;
        private Path folder;
        private int generations;

        Evolved(UnaryOperator<Path> evolve) {
            this.evolve = evolve;
        }

        @Override
        public void beforeAll(ExtensionContext context) throws IOException {
            root = Files.createTempDirectory("evolved-run");
            folder = evolve.apply(root.resolve("complete"));
            Properties settings = new Properties();
            try (var reader = Files.newBufferedReader(folder.resolve(RunFolder.SETTINGS))) {
                settings.load(reader);
            }
            generations = Integer.parseInt(settings.getProperty("generations"));
        }

        @Override
        public void afterAll(ExtensionContext context) throws IOException {
            try (Stream<Path> files = Files.walk(root)) {
                for (Path file : files.sorted(Comparator.reverseOrder()).toList()) {
                    Files.delete(file);
                }
            }
        }

        /** The complete run's folder: not to be changed (copy it first). */
        public Path folder() {
            return folder;
        }

        /** How many generations the complete run has. */
        public int generations() {
            return generations;
        }

        /** A copy of the complete run in the new folder {@code to}. */
        public Path copy(Path to) {
            return Folders.copy(folder, to);
        }

        /**
         * A copy in the new folder {@code to} as a stop after generation {@code last} was complete
         * leaves it: the later generation and best files gone, stats.csv cut after {@code last}'s
         * line (gone when {@code last} is -1, a stop before generation 0 was complete).
         */
        public Path stoppedAfter(int last, Path to) {
            try {
                Path copy = copy(to);
                for (int g = last + 1; g < generations; g++) {
                    Files.delete(copy.resolve(RunFolder.generationFileName(g)));
                    Files.delete(copy.resolve(RunFolder.bestFileName(g)));
                }
                Path stats = copy.resolve(RunFolder.STATS);
                List<String> lines = Files.readAllLines(stats);
                if (last < 0) {
                    Files.delete(stats);
                } else {
                    Files.writeString(stats, String.join("\n", lines.subList(0, last + 2)) + "\n");
                }
                return copy;
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }

        /** Asserts that {@code resumed} holds the complete run's files with the same bytes. */
        public void assertResumedTo(Path resumed) {
            Folders.assertIdentical(resumed, folder);
        }
    }
}
