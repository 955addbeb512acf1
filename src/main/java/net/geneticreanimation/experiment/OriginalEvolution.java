package net.geneticreanimation.experiment;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InputFiles;

/**
 * The 2009 program's measured evolution ({@code reference/original-evolution/}): for each of
 * its seeds, the best fitness of every generation, read from {@code seed-S/stats.csv} (a header
 * naming at least {@code generation} and {@code max}, then a line per generation from 0). Seeds
 * are kept in the order of their numbers, never in the file system's order. Immutable.
 *
 * @param folder the folder read
 * @param seeds  the seed numbers, ascending
 * @param bests  per seed (in the order of {@code seeds}), the best fitness of each generation, px
 */
public record OriginalEvolution(Path folder, List<Long> seeds, List<double[]> bests) {
    private static final Pattern SEED_FOLDER = Pattern.compile("seed-(\\d{1,9})");
    private static final long MAX_STATS_BYTES = 1024 * 1024;

    public OriginalEvolution {
        seeds = List.copyOf(seeds);
        bests = bests.stream().map(double[]::clone).toList();
    }

    /** Reads every {@code seed-S/stats.csv} under {@code folder}. */
    public static OriginalEvolution read(Path folder) throws InputFileException {
        if (!Files.isDirectory(folder)) {
            throw new InputFileException(folder, 0, "no such folder of the 2009 program's evolution");
        }
        List<Path> seedFolders = new ArrayList<>();
        try (DirectoryStream<Path> entries = Files.newDirectoryStream(folder)) {
            for (Path entry : entries) {
                if (SEED_FOLDER.matcher(entry.getFileName().toString()).matches() && Files.isDirectory(entry)) {
                    seedFolders.add(entry);
                }
            }
        } catch (IOException e) {
            throw new InputFileException(folder, 0, "cannot list: " + AtomicFiles.reason(e), e);
        }
        if (seedFolders.isEmpty()) {
            throw new InputFileException(folder, 0, "holds no seed-S folder of the 2009 program's evolution");
        }
        seedFolders.sort(Comparator.comparingLong(OriginalEvolution::seedOf));
        List<Long> seeds = new ArrayList<>();
        List<double[]> bests = new ArrayList<>();
        for (Path seedFolder : seedFolders) {
            seeds.add(seedOf(seedFolder));
            bests.add(readBests(seedFolder.resolve("stats.csv")));
        }
        return new OriginalEvolution(folder, seeds, bests);
    }

    private static long seedOf(Path seedFolder) {
        Matcher m = SEED_FOLDER.matcher(seedFolder.getFileName().toString());
        if (!m.matches()) {
            throw new IllegalArgumentException("not a seed folder: " + seedFolder);
        }
        return Long.parseLong(m.group(1));
    }

    /** The max column of a stats.csv, generation by generation. */
    static double[] readBests(Path file) throws InputFileException {
        List<String> lines = new String(InputFiles.read(file, MAX_STATS_BYTES, "statistics file"),
                StandardCharsets.UTF_8).lines().toList();
        if (lines.isEmpty()) {
            throw new InputFileException(file, 1, "is empty; expected a header naming generation and max");
        }
        List<String> header = List.of(lines.get(0).strip().split(","));
        int generationColumn = header.indexOf("generation");
        int maxColumn = header.indexOf("max");
        if (generationColumn < 0 || maxColumn < 0) {
            throw new InputFileException(file, 1, "expected a header naming generation and max");
        }
        double[] bests = new double[lines.size() - 1];
        for (int i = 1; i < lines.size(); i++) {
            String[] fields = lines.get(i).strip().split(",", -1);
            if (fields.length != header.size()) {
                throw new InputFileException(file, i + 1, "expected " + header.size() + " fields, found " + fields.length);
            }
            if (!fields[generationColumn].equals(Integer.toString(i - 1))) {
                throw new InputFileException(file, i + 1, "expected generation " + (i - 1) + ", found '"
                        + fields[generationColumn] + "'");
            }
            try {
                bests[i - 1] = Double.parseDouble(fields[maxColumn]);
            } catch (NumberFormatException e) {
                throw new InputFileException(file, i + 1, "max must be a number, was '" + fields[maxColumn] + "'");
            }
            if (!Double.isFinite(bests[i - 1])) {
                throw new InputFileException(file, i + 1, "max must be finite, was '" + fields[maxColumn] + "'");
            }
        }
        return bests;
    }

    /** How many generations every seed holds (the fewest of any). */
    public int generations() {
        return bests.stream().mapToInt(b -> b.length).min().orElse(0);
    }

    /** The best fitness of generation {@code generation} of every seed. */
    public double[] bestsOf(int generation) {
        return bests.stream().mapToDouble(b -> b[generation]).toArray();
    }
}
