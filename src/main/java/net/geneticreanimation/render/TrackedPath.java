package net.geneticreanimation.render;

import java.util.Arrays;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The path of a replay's tracked part so far, every {@link #EVERY} steps and the step shown, as
 * {@link DebugOverlay} draws it; grown as the replay goes on and worked out again only for
 * another track or a step back. Not thread-safe: one per view.
 */
public final class TrackedPath {
    /** Steps between two points of the path. */
    public static final int EVERY = 8;
    private ReplayTrack track;
    private double[] points = new double[64];
    private int count;
    private int upTo = -1;

    /** The path of {@code track} up to {@code step} (a step it has simulated): x then y, original pixels. */
    public double[] upTo(ReplayTrack shown, int step) {
        if (shown != track || step < upTo) {
            track = shown;
            count = 0;
            upTo = -1;
        }
        if (shown == null) {
            return new double[0];
        }
        for (int s = upTo < 0 ? 0 : upTo - upTo % EVERY + EVERY; s <= step; s += EVERY) {
            add(shown.frame(s));
            upTo = s;
        }
        double[] path = Arrays.copyOf(points, count + 2);
        ReplayFrame now = shown.frame(step);
        path[count] = now.pose().x(now.body().tracked());
        path[count + 1] = now.pose().y(now.body().tracked());
        return path;
    }

    private void add(ReplayFrame frame) {
        if (count + 2 > points.length) {
            points = Arrays.copyOf(points, points.length * 2);
        }
        points[count++] = frame.pose().x(frame.body().tracked());
        points[count++] = frame.pose().y(frame.body().tracked());
    }
}
