package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;

/** A map over three descriptors seen over two: each cell shows the best of the cells it stands for. */
class MapProjectionTest {
    private static final List<DescriptorAxis> AXES = List.of(new DescriptorAxis("a", 0, 1),
            new DescriptorAxis("b", 0, 2), new DescriptorAxis("c", -1, 1));

    @Test
    void eachCellShowsTheBestEliteSharingItsTwoCoordinates() {
        List<int[]> cells = List.of(new int[] {0, 0, 0}, new int[] {0, 0, 1}, new int[] {1, 2, 0}, new int[] {1, 2, 2},
                new int[] {1, 0, 2});
        double[] fitness = {5, 7, 3, 3, -2};
        MapProjection ab = MapProjection.of(AXES, new int[] {2, 3, 3}, cells, fitness, 0, 1, "px");
        assertThat(ab.grid().columns()).isEqualTo(2);
        assertThat(ab.grid().rows()).isEqualTo(3);
        assertThat(ab.grid().x().name()).isEqualTo("a");
        assertThat(ab.grid().at(0, 0)).isEqualTo(7);
        assertThat(ab.elite()[0]).isEqualTo(1);
        // Equals: the first in the archive's order.
        assertThat(ab.elite()[2 * 2 + 1]).isEqualTo(2);
        assertThat(ab.grid().at(1, 0)).isEqualTo(-2);
        assertThat(ab.grid().filled()).isEqualTo(3);
        assertThat(ab.elite()[1 * 2 + 0]).isEqualTo(-1);
        assertThat(Double.isNaN(ab.grid().at(0, 1))).isTrue();
        // Over c along x and a along y.
        MapProjection ca = MapProjection.of(AXES, new int[] {2, 3, 3}, cells, fitness, 2, 0, "px");
        assertThat(ca.grid().columns()).isEqualTo(3);
        assertThat(ca.grid().rows()).isEqualTo(2);
        assertThat(ca.grid().at(2, 1)).isEqualTo(3);
        assertThat(ca.elite()[1 * 3 + 2]).isEqualTo(3);
    }

    @Test
    void aCellOffTheMapOrTheSameDescriptorTwiceIsRefused() {
        assertThatThrownBy(() -> MapProjection.of(AXES, new int[] {2, 3, 3}, List.of(new int[] {2, 0, 0}),
                new double[] {1}, 0, 1, "px")).hasMessageContaining("not on the map");
        assertThatThrownBy(() -> MapProjection.of(AXES, new int[] {2, 3, 3}, List.of(), new double[0], 1, 1, "px"))
                .hasMessageContaining("two descriptors");
    }
}
