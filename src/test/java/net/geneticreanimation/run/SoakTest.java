package net.geneticreanimation.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A short soak in the suite; the long one is the {@code soak} command (docs/reliability.md).
 * Heap flatness is left to the command: a few generations say nothing about it.
 */
class SoakTest {
    @TempDir
    Path temp;

    @Test
    void aRunInFivePiecesEqualsTheRunStraightThrough() throws Exception {
        Soak soak = new Soak(SmallRuns.config(40, 4, 20, 21), 5, 10, 2);
        Soak.Result result = soak.execute(temp.resolve("whole"), temp.resolve("pieces"), SmallRuns.VERSION);
        assertThat(result.stops()).containsExactly(8, 15, 24, 31);
        assertThat(result.differences()).isEmpty();
        assertThat(result.files()).isEqualTo(2 * 40 + 2);
        assertThat(result.heap()).extracting(Soak.HeapSample::generation).containsExactly(9, 19, 29, 39);
    }
}
