package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.run.Soak;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code soak}: the long-run reliability check (heap stays flat; resuming in pieces changes nothing). */
@Command(name = "soak",
        defaultValueProvider = SoakCommand.Defaults.class,
        description = {"Long-run check. Evolves once straight through, sampling the heap after a full "
                + "garbage collection, then the same run stopped and resumed in pieces. Passes (exit 0) when "
                + "both run folders are identical byte for byte and the heap does not grow. Takes the "
                + "settings options of evolve."})
public final class SoakCommand implements Callable<Integer> {
    static final String GENERATIONS = "1000";
    static final String LIFESPAN = "20";

    /** The defaults: a long run of short lives on one thread, otherwise those of evolve. */
    static final class Defaults implements CommandLine.IDefaultValueProvider {
        private final SettingsOptions.Defaults evolve = new SettingsOptions.Defaults();

        @Override
        public String defaultValue(CommandLine.Model.ArgSpec argSpec) throws Exception {
            if (argSpec instanceof CommandLine.Model.OptionSpec option) {
                switch (option.longestName()) {
                    case "--generations":
                        return GENERATIONS;
                    case "--lifespan":
                        return LIFESPAN;
                    case "--threads":
                        return "1";
                    default:
                        break;
                }
            }
            return evolve.defaultValue(argSpec);
        }
    }

    /** Heap growth over the run that still counts as flat: far above noise, far below a leak per generation. */
    static final long FLAT_HEAP_BYTES = 16L * 1024 * 1024;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Mixin
    SettingsOptions settings;

    @Option(names = "--pieces", paramLabel = "N", defaultValue = "4",
            description = "Pieces the second run is made in, stopping and resuming between them (default: ${DEFAULT-VALUE}).")
    int pieces;

    @Option(names = "--sample-every", paramLabel = "N", defaultValue = "100",
            description = "Generations between heap samples (default: ${DEFAULT-VALUE}).")
    int sampleEvery;

    @Mixin
    ThreadsOption threads;

    @Option(names = "--dir", paramLabel = "DIR",
            description = "Keep both run folders under DIR (default: a temporary folder, removed afterwards).")
    Path dir;

    @Override
    public Integer call() throws Exception {
        RunConfig defaults = settings.resolve(SettingsFile.defaults()
                .with(Setting.GENERATIONS, GENERATIONS, "soak default")
                .with(Setting.LIFESPAN, LIFESPAN, "soak default"));
        if (pieces < 1 || pieces > defaults.generations()) {
            throw new CommandLine.ParameterException(spec.commandLine(),
                    "--pieces must be in 1.." + defaults.generations() + ", was " + pieces);
        }
        int threadCount = threads.count();
        if (sampleEvery < 1) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--sample-every must be at least 1, was "
                    + sampleEvery);
        }
        if (dir != null && OutputFiles.isRunFolder(dir)) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--dir " + dir + " is a run folder, which"
                    + " only its run writes; choose another folder for the soak's two runs");
        }
        Path base = dir != null ? dir : Files.createTempDirectory("genetic-reanimation-soak");
        Path whole = base.resolve("uninterrupted");
        Path inPieces = base.resolve("in-pieces");
        for (Path used : List.of(whole, inPieces)) {
            if (Files.exists(used, LinkOption.NOFOLLOW_LINKS)) {
                throw new CommandLine.ParameterException(spec.commandLine(), "--dir " + base + " already holds "
                        + used.getFileName() + " from an earlier soak; choose another --dir, or remove it first");
            }
        }
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "Soak: %d generations of %d %s, life span %d steps, seed %d%n",
                defaults.generations(), defaults.ga().populationSize(), defaults.blueprint().body().plural(),
                defaults.lifespan(), defaults.seed());
        out.flush();
        Soak soak = new Soak(defaults, pieces, sampleEvery, threadCount);
        try {
            long start = System.nanoTime();
            List<Soak.HeapSample> heap = soak.runWhole(whole, Version.current());
            out.printf(Locale.ROOT, "  uninterrupted run: %.1f s%n", (System.nanoTime() - start) / 1e9);
            for (Soak.HeapSample sample : heap) {
                out.printf(Locale.ROOT, "    heap used after GC at generation %6d: %7.2f MB%n", sample.generation(),
                        mb(sample.usedBytes()));
            }
            long growth = heap.isEmpty() ? 0 : heap.get(heap.size() - 1).usedBytes() - heap.get(0).usedBytes();
            out.printf(Locale.ROOT, "  heap growth from first to last sample: %+.2f MB (flat: below %.0f MB)%n",
                    mb(growth), mb(FLAT_HEAP_BYTES));
            out.flush();

            start = System.nanoTime();
            List<Integer> ends = soak.runInPieces(inPieces, Version.current());
            out.printf(Locale.ROOT, "  run in %d pieces (stopped after generations %s, then resumed): %.1f s%n",
                    pieces, soak.stops().isEmpty() ? "none" : soak.stops(), (System.nanoTime() - start) / 1e9);
            List<Integer> planned = new ArrayList<>(soak.stops());
            planned.add(defaults.generations() - 1);
            boolean stoppedAsPlanned = ends.equals(planned);
            out.printf(Locale.ROOT, "  pieces ended after generations %s: %s%n", ends,
                    stoppedAsPlanned ? "as planned" : "NOT as planned " + planned);
            List<String> differences = Soak.differences(whole, inPieces);
            out.printf(Locale.ROOT, "  folders identical byte for byte: %s (%d files)%n",
                    differences.isEmpty() ? "yes" : "NO, differing: " + differences, Soak.names(whole).size());
            if (dir != null) {
                out.printf(Locale.ROOT, "  folders kept in %s%n", dir);
            }
            boolean pass = growth < FLAT_HEAP_BYTES && differences.isEmpty() && stoppedAsPlanned;
            out.println(pass ? "PASS" : "FAIL");
            return pass ? ExitCode.OK : ExitCode.FAILURE;
        } finally {
            if (dir == null) {
                deleteTree(base);
            }
        }
    }

    private static double mb(long bytes) {
        return bytes / (1024.0 * 1024.0);
    }

    private static void deleteTree(Path root) throws IOException {
        try (Stream<Path> paths = Files.walk(root)) {
            for (Path path : paths.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(path);
            }
        }
    }
}
