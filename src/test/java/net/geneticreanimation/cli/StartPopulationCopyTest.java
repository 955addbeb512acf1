package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.GeneticReanimation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code evolve --from} keeps the starting population byte for byte, read once, whatever it is. */
class StartPopulationCopyTest {
    private static final String[] SMALL = {"--generations", "2", "--lifespan", "30", "--threads", "1"};

    @TempDir
    Path temp;

    /** A population file as a Windows editor may save it: byte order mark, non-ASCII comments, CRLF. */
    private static byte[] windowsPopulation() {
        SplittableRandom random = new SplittableRandom(4);
        List<Individual> individuals = IntStream.range(0, 4)
                .mapToObj(i -> new Individual(Genome.random(Blueprint.ORIGINAL.genomeLength(), random), Score.of(i)))
                .toList();
        String text = PopulationFile.format(individuals).replaceFirst("populationeSize", "populationeSize (Umeå, größe)")
                .replace("\n", "\r\n");
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        bytes.writeBytes(new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF});
        bytes.writeBytes(text.getBytes(StandardCharsets.UTF_8));
        return bytes.toByteArray();
    }

    private static String[] evolve(String from, Path out) {
        List<String> args = new java.util.ArrayList<>(List.of("evolve", "--from", from, "--out", out.toString()));
        args.addAll(List.of(SMALL));
        return args.toArray(String[]::new);
    }

    @Test
    void aFileWithAByteOrderMarkAndNonAsciiTextIsCopiedAsItIsAndTheRunResumes() throws Exception {
        byte[] original = windowsPopulation();
        Path from = Files.write(temp.resolve("from-windows.txt"), original);
        Path run = temp.resolve("run");
        GeneticReanimation.Result result = GeneticReanimation.run(evolve(from.toString(), run));
        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(Files.readAllBytes(run.resolve(RunFolder.INITIAL_POPULATION))).isEqualTo(original);

        // As a kill before generation 0 was complete leaves it: the copy is what the run restarts from.
        for (String name : List.of(RunFolder.STATS, RunFolder.generationFileName(0), RunFolder.bestFileName(0),
                RunFolder.generationFileName(1), RunFolder.bestFileName(1))) {
            Files.delete(run.resolve(name));
        }
        assertThat(ResumePoint.read(run).startPopulation()).isPresent();
        GeneticReanimation.Result resumed = GeneticReanimation.run("evolve", "--resume", run.toString());
        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
    }

    @Test
    void aPipeIsReadOnceAndItsBytesAreKept() throws Exception {
        byte[] original = windowsPopulation();
        Path run = temp.resolve("piped");
        Process process = GeneticReanimation.start(temp.resolve("logs"), evolve("/dev/stdin", run));
        try (OutputStream in = process.getOutputStream()) {
            in.write(original);
        }
        assertThat(process.waitFor()).as(Files.readString(temp.resolve("logs").resolve("err.txt"))).isZero();
        assertThat(Files.readAllBytes(run.resolve(RunFolder.INITIAL_POPULATION))).isEqualTo(original);
    }
}
