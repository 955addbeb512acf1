package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import net.geneticreanimation.render.BehaviourScatter;
import net.geneticreanimation.render.DescriptorAxis;

/**
 * A novelty run's archive as the map view shows it, with no widget: its members' behaviours over
 * two descriptors (those that entered in the generation shown marked newest), and each member's
 * life, to replay when its point is clicked. Immutable.
 *
 * @param members each point's life, in the points' order
 */
record ScatterShown(int generation, List<String> descriptors, int x, int y, DescriptorAxis xAxis, DescriptorAxis yAxis,
                    List<BehaviourScatter.Point> points, List<MapShown.Elite> members, String caption)
        implements MapView.Shown {
    ScatterShown {
        descriptors = List.copyOf(descriptors);
        points = List.copyOf(points);
        Objects.requireNonNull(xAxis, "xAxis");
        Objects.requireNonNull(yAxis, "yAxis");
        Objects.requireNonNull(caption, "caption");
        if (x < 0 || y < 0 || x >= descriptors.size() || y >= descriptors.size() || x == y) {
            throw new IllegalArgumentException("two descriptors of " + descriptors.size() + ", was " + x + " and " + y);
        }
        if (members.size() != points.size() || members.contains(null)) {
            throw new IllegalArgumentException("a life for each of the " + points.size() + " points");
        }
        members = Collections.unmodifiableList(new ArrayList<>(members));
    }

    /** The point whose life is individual {@code index} of generation {@code generation}, or -1. */
    int pointOf(int generation, int index) {
        for (int k = 0; k < members.size(); k++) {
            if (members.get(k).generation() == generation && members.get(k).index() == index) {
                return k;
            }
        }
        return -1;
    }
}
