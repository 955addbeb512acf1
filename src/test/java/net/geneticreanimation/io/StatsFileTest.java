package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.evolution.Score;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class StatsFileTest {
    @TempDir
    Path folder;

    private static final List<StatsFile.Row> ROWS = List.of(
            new StatsFile.Row(0, -12.5, 0.1 + 0.2, 1.0e-7, 0),
            new StatsFile.Row(1, Score.FAILED_FITNESS, Score.FAILED_FITNESS, Score.FAILED_FITNESS, 4),
            new StatsFile.Row(2, 3, 123456.789, 9.87654321e12, 1));

    @Test
    void theFileHoldsTheHeaderAndOneLinePerGenerationAsJavaPrintsNumbers() {
        assertThat(StatsFile.format(ROWS)).isEqualTo("generation,min,mean,max,failed\n"
                + "0,-12.5,0.30000000000000004,1.0E-7,0\n"
                + "1,-1.0E9,-1.0E9,-1.0E9,4\n"
                + "2,3.0,123456.789,9.87654321E12,1\n");
    }

    @Test
    void readingWhatWasWrittenGivesTheSameRowsAndWritingThemAgainTheSameBytes() throws Exception {
        Path file = folder.resolve("stats.csv");
        StatsFile.write(file, ROWS);
        byte[] written = Files.readAllBytes(file);

        List<StatsFile.Row> read = StatsFile.read(file, 10);
        StatsFile.write(file, read);

        assertThat(read).isEqualTo(ROWS);
        assertThat(Files.readAllBytes(file)).isEqualTo(written);
    }

    @Test
    void aGenerationInWhichEveryWormFailedHasNoFitness() {
        assertThat(ROWS.get(0).anyCompleted()).isTrue();
        assertThat(ROWS.get(1).anyCompleted()).isFalse();
    }

    @Test
    void anAbsentFileHoldsNoGenerations() throws Exception {
        assertThat(StatsFile.read(folder.resolve("stats.csv"), 5)).isEmpty();
        assertThat(StatsFile.count(folder.resolve("stats.csv"))).isZero();
    }

    @Test
    void aNumberSpelledOtherwiseThanTheProgramWritesItIsRefusedWithItsLine() throws IOException {
        Path file = folder.resolve("stats.csv");
        Files.writeString(file, "generation,min,mean,max,failed\n0,1.0,2.0,3.0,0\n1,1.50,2.0,3.0,0\n");
        assertThatThrownBy(() -> StatsFile.read(file, 5))
                .isInstanceOf(InputFileException.class)
                .hasMessage(file + ":3: is not written as this program writes it ('1,1.5,2.0,3.0,0'); was it edited?");
    }

    @Test
    void aLineOutOfOrderIsRefused() throws IOException {
        Path file = folder.resolve("stats.csv");
        Files.writeString(file, "generation,min,mean,max,failed\n1,1.0,2.0,3.0,0\n");
        assertThatThrownBy(() -> StatsFile.read(file, 5))
                .hasMessage(file + ":2: expected generation 0 as 5 comma-separated values, found '1,1.0,2.0,3.0,0'");
    }

    @Test
    void aNonFiniteFitnessIsRefused() throws IOException {
        Path file = folder.resolve("stats.csv");
        Files.writeString(file, "generation,min,mean,max,failed\n0,NaN,2.0,3.0,0\n");
        assertThatThrownBy(() -> StatsFile.read(file, 5))
                .hasMessageStartingWith(file + ":2: expected finite numbers");
    }

    @Test
    void theCountIsTheNumberOfLinesAfterTheHeader() throws Exception {
        Path file = folder.resolve("stats.csv");
        StatsFile.write(file, ROWS);
        assertThat(StatsFile.count(file)).isEqualTo(3);
    }
}
