package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The scatter of a novelty search's behaviours, drawn headless, and its picking. */
class BehaviourScatterTest {
    private static final DescriptorAxis X = new DescriptorAxis("airborne share", 0, 1);
    private static final DescriptorAxis Y = new DescriptorAxis("turns per life", 0, 10);

    @Test
    void eachBehaviourIsADotWhereItsValuesSayTheNewestOverTheArchive() {
        List<BehaviourScatter.Point> points = List.of(new BehaviourScatter.Point(0, 0, false),
                new BehaviourScatter.Point(1, 10, false), new BehaviourScatter.Point(0.5, 5, true),
                new BehaviourScatter.Point(2, -3, true));
        BufferedImage image = BehaviourScatter.image(X, Y, points, 400, 300, "generation 3");
        Rectangle plot = BehaviourScatter.plotArea(400, 300);
        Point low = BehaviourScatter.position(X, Y, 400, 300, points.get(0));
        Point high = BehaviourScatter.position(X, Y, 400, 300, points.get(1));
        Point middle = BehaviourScatter.position(X, Y, 400, 300, points.get(2));
        assertThat(low).isEqualTo(new Point(plot.x, plot.y + plot.height - 1));
        assertThat(high).isEqualTo(new Point(plot.x + plot.width - 1, plot.y));
        assertThat(Math.abs(middle.x - plot.getCenterX())).isLessThanOrEqualTo(1);
        assertThat(Math.abs(middle.y - plot.getCenterY())).isLessThanOrEqualTo(1);
        assertThat(new Color(image.getRGB(middle.x, middle.y))).isEqualTo(BehaviourScatter.NEWEST);
        assertThat(new Color(image.getRGB(low.x + 1, low.y - 1))).isEqualTo(BehaviourScatter.ARCHIVE);
        // Beyond the range: at the corner.
        Point beyond = BehaviourScatter.position(X, Y, 400, 300, points.get(3));
        assertThat(beyond).isEqualTo(new Point(plot.x + plot.width - 1, plot.y + plot.height - 1));
        // Empty elsewhere.
        assertThat(new Color(image.getRGB(middle.x + 30, middle.y + 20))).isEqualTo(Palette.PLOT_BACKGROUND);
    }

    @Test
    void aClickPicksTheNearestWithinReach() {
        List<BehaviourScatter.Point> points = List.of(new BehaviourScatter.Point(0.2, 2, false),
                new BehaviourScatter.Point(0.8, 8, false), new BehaviourScatter.Point(0.8, 8, true));
        Point first = BehaviourScatter.position(X, Y, 400, 300, points.get(0));
        assertThat(BehaviourScatter.pointAt(X, Y, 400, 300, points, first.x + 2, first.y - 2)).isZero();
        assertThat(BehaviourScatter.pointAt(X, Y, 400, 300, points, first.x + BehaviourScatter.REACH + 1, first.y))
                .isEqualTo(-1);
        Point both = BehaviourScatter.position(X, Y, 400, 300, points.get(1));
        assertThat(BehaviourScatter.pointAt(X, Y, 400, 300, points, both.x, both.y)).as("the newest, drawn on top")
                .isEqualTo(2);
    }
}
