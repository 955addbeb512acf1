package net.geneticreanimation.search;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.evolution.Genome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class EliteMapTest {
    private static final Path FILE = Path.of("archive-3.txt");

    private static EliteMap empty() {
        return new EliteMap(List.of("airborne", "turns"), new int[] {4, 5}, new double[] {0, -10},
                new double[] {1, 10}, 100);
    }

    private static Genome genome(double gene) {
        return new Genome(new double[] {gene, -gene, 0.5});
    }

    @Test
    void keepsTheFittestOfEachCellAndCountsCoverageAndQdScore() {
        EliteMap map = empty().with(5, new double[] {0.1, -9}, genome(0.1))
                .with(7, new double[] {0.2, -8}, genome(0.2))
                .with(6, new double[] {0.24, -6.5}, genome(0.3))
                .with(-3, new double[] {0.9, 9.99}, genome(0.4));
        assertThat(map.elites()).hasSize(2);
        assertThat(map.at(0, 0).orElseThrow().fitness()).isEqualTo(7);
        assertThat(map.at(0, 0).orElseThrow().genome()).isEqualTo(genome(0.2));
        assertThat(map.at(3, 4).orElseThrow().fitness()).isEqualTo(-3);
        assertThat(map.at(1, 1)).isEmpty();
        assertThat(map.coverage()).isEqualTo(2.0 / 20);
        assertThat(map.qdScore()).isEqualTo(7 + 100 - 3 + 100);
        assertThat(map.with(7, new double[] {0.1, -9}, genome(0.9))).as("a tie keeps the elite").isSameAs(map);
    }

    @Test
    void valuesBeyondTheRangeFallInTheEdgeCells() {
        EliteMap map = empty();
        assertThat(map.cellOf(new double[] {-5, 100})).containsExactly(0, 4);
        assertThat(map.cellOf(new double[] {1, 10})).containsExactly(3, 4);
        assertThat(map.cellOf(new double[] {0.25, 0})).containsExactly(1, 2);
        assertThat(map.cellOf(new double[] {Double.NaN, -10})).containsExactly(0, 0);
    }

    @Test
    void readsBackTheSameBits(@TempDir Path dir) throws Exception {
        EliteMap map = empty().with(1.0 / 3, new double[] {0.7, Math.PI}, genome(1.0 / 7))
                .with(-2.5e-7, new double[] {0.01, -9.5}, genome(-1));
        Path file = dir.resolve("archive-0.txt");
        Files.writeString(file, map.text());
        EliteMap read = EliteMap.read(file);
        assertThat(read.text()).isEqualTo(map.text());
        assertThat(read.descriptors()).containsExactly("airborne", "turns");
        assertThat(read.resolution()).containsExactly(4, 5);
        assertThat(read.low()).containsExactly(0, -10);
        assertThat(read.high()).containsExactly(1, 10);
        assertThat(read.qdShift()).isEqualTo(100);
        assertThat(read.elites().get(1).values()).containsExactly(0.7, Math.PI);
        assertThat(read.elites().get(1).fitness()).isEqualTo(1.0 / 3);
        assertThat(read.elites().get(0).cell()).containsExactly(0, 0);
        assertThat(EliteMap.parse(FILE, empty().text()).elites()).isEmpty();
    }

    @Test
    void refusesAMalformedFileNamingItsLine() {
        String good = empty().with(5, new double[] {0.1, -9}, genome(0.1))
                .with(6, new double[] {0.9, 9}, genome(0.2)).text();
        assertRefused(good.replace("format=map-elites-1", "format=map-elites-2"), 2, "format map-elites-2");
        assertRefused(good.replace("resolution=4,5", "resolution=4,0"), 4, "a grid of 0 cells");
        assertRefused(good.replace("resolution=4,5", "resolution=4"), 4, "needs 2 values");
        assertRefused(good.replace("high=1.0,10.0", "high=1.0,-10.0"), 6, "its low below its high");
        assertRefused(good.replace("low=0.0", "lo=0.0"), 5, "expected low=");
        assertRefused(good.replace("elites=2", "elites=3"), 12, "holds 2");
        assertRefused(good.replace("elites=2", "elites=1"), 11, "more lines");
        assertRefused(good.replace("\n0 0 5.0", "\n0 1 5.0"), 10, "is not the one its descriptor values");
        assertRefused(good.replace("\n0 0 5.0 0.1 -9.0 0.1", "\n0 0 5.0 0.1 -9.0 1.5"), 10, "gene 1 is outside");
        assertRefused(good.replace("\n0 0 5.0", "\n0 0 NaN"), 10, "finite");
        assertRefused(good.replace("\n0 0 5.0", "\n0 0"), 10, "not 7");
        String[] lines = good.split("\n");
        assertRefused(String.join("\n", lines[0], lines[1], lines[2], lines[3], lines[4], lines[5], lines[6],
                lines[7], lines[8], lines[10], lines[9]) + "\n", 11, "ascending cell order");
        assertRefused("hello\n", 1, "is not a MAP-Elites archive");
        assertRefused(good.substring(0, good.indexOf("qd-shift")), 7, "expected qd-shift=");
        assertThatThrownBy(() -> EliteMap.parse(FILE, good.replace("\n0 0 5.0", "\n0 0 x")))
                .hasMessage("archive-3.txt:10: not a number: \"x\"");
    }

    private static void assertRefused(String text, int line, String problem) {
        assertThatThrownBy(() -> EliteMap.parse(FILE, text)).isInstanceOf(Archives.Unreadable.class)
                .satisfies(e -> assertThat(((Archives.Unreadable) e).line()).isEqualTo(line))
                .hasMessageStartingWith("archive-3.txt:" + line + ": ").hasMessageContaining(problem)
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }

    @Test
    void refusesAGridOfNoCellsOrOneDescriptor() {
        assertThatThrownBy(() -> new EliteMap(List.of("a", "b"), new int[] {0, 3}, new double[] {0, 0},
                new double[] {1, 1}, 0)).hasMessageContaining("a grid of 0 cells");
        assertThatThrownBy(() -> new EliteMap(List.of("a"), new int[] {3}, new double[] {0}, new double[] {1}, 0))
                .hasMessageContaining("two or more descriptors");
    }
}
