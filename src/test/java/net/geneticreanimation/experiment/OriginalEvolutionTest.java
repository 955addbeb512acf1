package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.geneticreanimation.io.InputFileException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The 2009 program's measured evolution, read from its seed folders in the order of their numbers. */
class OriginalEvolutionTest {
    private static final Path SHIPPED = Path.of("reference", "original-evolution");

    @TempDir
    Path temp;

    private Path seed(String name, String stats) throws Exception {
        Path folder = Files.createDirectories(temp.resolve(name));
        Files.writeString(folder.resolve("stats.csv"), stats);
        return folder;
    }

    @Test
    void everySeedsBestsAreReadInTheOrderOfTheSeedNumbers() throws Exception {
        seed("seed-10", "generation,min,mean,max\n0,1,2,30\n1,1,2,31\n2,1,2,32\n");
        seed("seed-2", "max,generation\n20,0\n21,1\n");
        Files.createDirectories(temp.resolve("notes"));

        OriginalEvolution original = OriginalEvolution.read(temp);

        assertThat(original.seeds()).containsExactly(2L, 10L);
        assertThat(original.bests().get(0)).containsExactly(20, 21);
        assertThat(original.generations()).as("the fewest of any seed").isEqualTo(2);
        assertThat(original.bestsOf(1)).containsExactly(21, 31);
    }

    @Test
    void aFolderWithoutSeedsOrAStatsFileOfAnotherShapeIsRefusedWithItsLine() throws Exception {
        assertThatThrownBy(() -> OriginalEvolution.read(temp.resolve("absent"))).isInstanceOf(InputFileException.class)
                .hasMessageEndingWith(": no such folder of the 2009 program's evolution");
        assertThatThrownBy(() -> OriginalEvolution.read(temp)).isInstanceOf(InputFileException.class)
                .hasMessage(temp + ": holds no seed-S folder of the 2009 program's evolution");

        String[][] cases = {
                {"", ":1: is empty"},
                {"generation,min\n0,1\n", ":1: expected a header naming generation and max"},
                {"generation,max\n0,1,2\n", ":2: expected 2 fields, found 3"},
                {"generation,max\n0,1\n2,1\n", ":3: expected generation 1, found '2'"},
                {"generation,max\n0,x\n", ":2: max must be a number, was 'x'"},
                {"generation,max\n0,NaN\n", ":2: max must be finite, was 'NaN'"}};
        for (String[] bad : cases) {
            Path folder = seed("seed-1", bad[0]);
            assertThatThrownBy(() -> OriginalEvolution.read(temp)).as(bad[0]).isInstanceOf(InputFileException.class)
                    .hasMessageStartingWith(folder.resolve("stats.csv") + bad[1]);
        }
    }

    /** Moved here from cli.CompareOriginalCommandTest: the shipped measurements, read through the API. */
    @Test
    void theShippedEvolutionOfTheOriginalHoldsTwentyFourSeedsOfTwentyGenerationsInSeedOrder() throws InputFileException {
        OriginalEvolution original = OriginalEvolution.read(SHIPPED);

        assertThat(original.seeds()).hasSize(24).isSorted().startsWith(1L, 2L, 3L).endsWith(24L);
        assertThat(original.generations()).isEqualTo(20);
        // seed-10's first line of stats.csv, read as written: the max column, not the printed one.
        assertThat(original.bestsOf(0)[9]).isEqualTo(Double.parseDouble(maxOfGeneration0(SHIPPED.resolve("seed-10"))));
    }

    private static String maxOfGeneration0(Path seed) {
        try {
            return Files.readAllLines(seed.resolve("stats.csv")).get(1).split(",")[3];
        } catch (IOException e) {
            throw new AssertionError(e);
        }
    }
}
