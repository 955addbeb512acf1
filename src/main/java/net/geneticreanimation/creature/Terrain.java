package net.geneticreanimation.creature;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.World;

/**
 * The ground of a world, as data (docs/terrains.md): a base polyline of points (none: level at
 * the ground's top, y = 190) and generators ({@link TerrainFeature}) that shape it, with the seed
 * of what is random in them. It gives the ground's profile, a polyline in original pixels (y
 * down; two points at one x make a vertical face), level before its first point and after its
 * last, and builds it into a jbox2d world as convex polygons whose skin is the run's surface's.
 * {@link #FLAT} is the original's ground, which {@code Arena} builds as its one box, byte for byte
 * as before terrains existed. Immutable and thread-safe.
 */
public final class Terrain {
    /** The ground's left end, px: the original's 8000 px ground centred at x = 400. */
    public static final double LEFT_PX = 400 - 8000 / 2.0;
    /** The ground's right end, px: 80,000 px from its left end, so that no animal runs off it. */
    public static final double RIGHT_PX = LEFT_PX + 80_000;
    /**
     * The start: from the wall to this x the ground must be level, px: the original's worm reaches
     * x = −230 at the start. An animal reaching beyond it is placed on the ground under it.
     */
    public static final double START_END_PX = -220;
    /** The highest and lowest the start may be, px: above the wall's foot, so nothing escapes under it. */
    public static final double START_TOP_PX = -50;
    public static final double START_BOTTOM_PX = PixelScale.GROUND_TOP_PX;
    /** How far the ground may reach above or below the original's top, px. */
    public static final double MAX_RISE_PX = 5000;
    /** The most points a profile may have: enough for 20,000 px of hills at their finest. */
    public static final int MAX_POINTS = 20_000;
    /** Profile points closer than this in x are one x, px: a polygon narrower than it would be degenerate. */
    static final double MIN_WIDTH_PX = 1;
    /** How far the ground's polygons reach below its lowest point, px: the original ground's thickness. */
    public static final double THICKNESS_PX = 100;

    public static final Terrain FLAT = new Terrain("flat", 1, List.of(), List.of());

    /** A point of the base polyline, px. */
    public record Point(double xPx, double yPx) {
    }

    /** A generator line: its kind and its values, in the order of {@link TerrainFeature#parameters}. */
    public record Feature(TerrainFeature kind, List<Double> values) {
        public Feature {
            Objects.requireNonNull(kind, "kind");
            values = List.copyOf(values);
            if (values.size() != kind.parameters().size()) {
                throw new IllegalArgumentException(kind.key() + " takes " + kind.parameters().size() + " values");
            }
        }

        double[] array() {
            return values.stream().mapToDouble(Double::doubleValue).toArray();
        }
    }

    /** What is wrong with a terrain: the point or feature at fault (its index), or the whole (-1 for both). */
    public record Problem(int point, int feature, String message) {
    }

    private final String name;
    private final long seed;
    private final List<Point> points;
    private final List<Feature> features;
    private final double[] xs;
    private final double[] ys;

    private Terrain(String name, long seed, List<Point> points, List<Feature> features) {
        this.name = name;
        this.seed = seed;
        this.points = List.copyOf(points);
        this.features = List.copyOf(features);
        double[][] profile = profile(this.seed, this.points, this.features);
        this.xs = profile[0];
        this.ys = profile[1];
    }

    /** The terrain of these lines, checked: {@link #problem} must have found nothing. */
    public static Terrain of(String name, long seed, List<Point> points, List<Feature> features) {
        Problem problem = problem(seed, points, features);
        if (problem != null) {
            throw new IllegalArgumentException("terrain " + name + ": " + problem.message());
        }
        return new Terrain(name, seed, points, features);
    }

    /** What is wrong with a terrain of these lines, or null. Each feature's values must be in their ranges. */
    public static Problem problem(long seed, List<Point> points, List<Feature> features) {
        for (int i = 0; i < points.size(); i++) {
            Point p = points.get(i);
            if (!(p.xPx() >= LEFT_PX && p.xPx() <= RIGHT_PX)) {
                return new Problem(i, -1, "x must be on the ground, in [" + LEFT_PX + ", " + RIGHT_PX + "], was "
                        + p.xPx());
            }
            if (!(Math.abs(p.yPx() - PixelScale.GROUND_TOP_PX) <= MAX_RISE_PX)) {
                return new Problem(i, -1, "y must be within " + MAX_RISE_PX + " px of the ground's top (190), was "
                        + p.yPx());
            }
            if (i > 0 && p.xPx() < points.get(i - 1).xPx()) {
                return new Problem(i, -1, "x goes backwards (" + p.xPx() + " after " + points.get(i - 1).xPx()
                        + "): the ground is a profile from left to right, with no overhang");
            }
            if (i > 1 && p.xPx() == points.get(i - 2).xPx()) {
                return new Problem(i, -1, "a third point at x = " + p.xPx() + ": a vertical face has two");
            }
            if (i > 0 && p.xPx() > points.get(i - 1).xPx() && p.xPx() - points.get(i - 1).xPx() < MIN_WIDTH_PX) {
                return new Problem(i, -1, "x is less than " + MIN_WIDTH_PX + " px from the point before: make it a"
                        + " vertical face (the same x) or move it");
            }
        }
        if (!points.isEmpty()) {
            double level = base(points, START_END_PX, false);
            for (int i = 0; i < points.size() && points.get(i).xPx() < START_END_PX; i++) {
                double y = points.get(i).yPx();
                if (y < level) {
                    return new Problem(i, -1, "the start inside the ground: the ground must be level from the wall to"
                            + " x = " + START_END_PX + ", where the animal starts, and rises here");
                }
                if (y > level) {
                    return new Problem(i, -1, "a gap under the start: the ground must be level from the wall to"
                            + " x = " + START_END_PX + ", where the animal starts, and falls here");
                }
            }
            if (!(level >= START_TOP_PX && level <= START_BOTTOM_PX)) {
                return new Problem(0, -1, "the start must be in [" + START_TOP_PX + ", " + START_BOTTOM_PX
                        + "] (the wall's foot), was y = " + level);
            }
        }
        for (int f = 0; f < features.size(); f++) {
            Feature feature = features.get(f);
            double[] v = feature.array();
            String message = feature.kind().problem(v);
            if (message != null) {
                return new Problem(-1, f, message);
            }
        }
        double[][] profile = profile(seed, points, features);
        if (profile[0].length > MAX_POINTS) {
            return new Problem(-1, features.isEmpty() ? -1 : features.size() - 1, "the ground has "
                    + profile[0].length + " points, more than the " + MAX_POINTS + " a terrain may have");
        }
        for (double y : profile[1]) {
            if (!(Math.abs(y - PixelScale.GROUND_TOP_PX) <= MAX_RISE_PX)) {
                return new Problem(-1, features.isEmpty() ? -1 : features.size() - 1, "the features take the"
                        + " ground to y = " + y + ", more than " + MAX_RISE_PX + " px from the ground's top (190)");
            }
        }
        return null;
    }

    /** The base polyline's y at x: its left or right limit at a vertical face. */
    private static double base(List<Point> points, double x, boolean right) {
        if (points.isEmpty()) {
            return PixelScale.GROUND_TOP_PX;
        }
        if (x < points.get(0).xPx() || (x == points.get(0).xPx() && !right)) {
            return points.get(0).yPx();
        }
        for (int i = points.size() - 1; i >= 0; i--) {
            Point p = points.get(i);
            if (p.xPx() < x || (p.xPx() == x && right)) {
                if (p.xPx() == x || i == points.size() - 1) {
                    return p.yPx();
                }
                Point q = points.get(i + 1);
                return p.yPx() + (q.yPx() - p.yPx()) * (x - p.xPx()) / (q.xPx() - p.xPx());
            }
        }
        return points.get(0).yPx();
    }

    private static double[][] profile(long seed, List<Point> points, List<Feature> features) {
        SplittableRandom root = new SplittableRandom(seed);
        List<double[]> values = new ArrayList<>();
        List<double[]> drawn = new ArrayList<>();
        List<Double> bends = new ArrayList<>();
        for (Point p : points) {
            bends.add(p.xPx());
        }
        for (Feature feature : features) {
            double[] v = feature.array();
            double[] d = feature.kind().draw(v, root.split());
            values.add(v);
            drawn.add(d);
            feature.kind().bends(v, d, bends);
        }
        double[] sorted = bends.stream().mapToDouble(Double::doubleValue).sorted().distinct().toArray();
        double[] lefts = new double[sorted.length];
        double[] rights = new double[sorted.length];
        for (int k = 0; k < sorted.length; k++) {
            double x = sorted[k];
            lefts[k] = base(points, x, false);
            rights[k] = base(points, x, true);
            for (int f = 0; f < features.size(); f++) {
                TerrainFeature kind = features.get(f).kind();
                lefts[k] += kind.offset(values.get(f), drawn.get(f), x, false);
                rights[k] += kind.offset(values.get(f), drawn.get(f), x, true);
            }
        }
        // Bends closer than MIN_WIDTH_PX are one (a narrower polygon would be degenerate); a jump is always kept.
        double[] outX = new double[2 * sorted.length];
        double[] outY = new double[2 * sorted.length];
        int n = 0;
        double lastX = Double.NEGATIVE_INFINITY;
        int nextJump = nextJump(sorted, lefts, rights, 0);
        for (int k = 0; k < sorted.length; k++) {
            double x = sorted[k];
            boolean jump = k == nextJump;
            if (jump) {
                nextJump = nextJump(sorted, lefts, rights, k + 1);
            } else if (x - lastX < MIN_WIDTH_PX || (nextJump < sorted.length && sorted[nextJump] - x < MIN_WIDTH_PX)) {
                continue;
            }
            lastX = x;
            n = add(outX, outY, n, x, lefts[k]);
            if (rights[k] != lefts[k]) {
                n = add(outX, outY, n, x, rights[k]);
            }
        }
        return new double[][] {Arrays.copyOf(outX, n), Arrays.copyOf(outY, n)};
    }

    private static int nextJump(double[] xs, double[] lefts, double[] rights, int from) {
        int k = from;
        while (k < xs.length && lefts[k] == rights[k]) {
            k++;
        }
        return k;
    }

    /** Adds a point, dropping the middle one of three at one height in a row (a level stretch is one piece). */
    private static int add(double[] xs, double[] ys, int n, double x, double y) {
        if (n >= 2 && ys[n - 1] == y && ys[n - 2] == y && xs[n - 1] != xs[n - 2]) {
            xs[n - 1] = x;
            return n;
        }
        xs[n] = x;
        ys[n] = y;
        return n + 1;
    }

    public String name() {
        return name;
    }

    /** The seed of what is random in the generators. */
    public long seed() {
        return seed;
    }

    public List<Point> points() {
        return points;
    }

    public List<Feature> features() {
        return features;
    }

    /** Whether this is the original's level ground, built as its one box. */
    public boolean isFlat() {
        return points.isEmpty() && features.isEmpty();
    }

    /** Whether anything in it is random: a new seed gives new ground. */
    public boolean isRandom() {
        return features.stream().anyMatch(f -> f.kind() == TerrainFeature.HILLS || f.kind() == TerrainFeature.ROUGH);
    }

    /** The same lines drawn with another seed. */
    public Terrain reseeded(long newSeed) {
        return new Terrain(name, newSeed, points, features);
    }

    /** This terrain under another name. */
    public Terrain named(String newName) {
        return new Terrain(newName, seed, points, features);
    }

    /** How many points the profile has. */
    public int profilePoints() {
        return xs.length;
    }

    /** The profile's point i, px. */
    public double profileX(int i) {
        return xs[i];
    }

    public double profileY(int i) {
        return ys[i];
    }

    /** The start's height, px: the ground's y from the wall to {@link #START_END_PX}. */
    public double startYPx() {
        return groundYPx(START_END_PX - MIN_WIDTH_PX);
    }

    /** The ground's y at x, px (y down): at a vertical face, the higher of its two ends. */
    public double groundYPx(double x) {
        if (xs.length == 0) {
            return PixelScale.GROUND_TOP_PX;
        }
        if (x < xs[0]) {
            return ys[0];
        }
        int last = xs.length - 1;
        if (x > xs[last]) {
            return ys[last];
        }
        int i = Arrays.binarySearch(xs, x);
        if (i >= 0) {
            double y = ys[i];
            if (i + 1 < xs.length && xs[i + 1] == x) {
                y = Math.min(y, ys[i + 1]);
            }
            if (i > 0 && xs[i - 1] == x) {
                y = Math.min(y, ys[i - 1]);
            }
            return y;
        }
        int right = -i - 1;
        int left = right - 1;
        return ys[left] + (ys[right] - ys[left]) * (x - xs[left]) / (xs[right] - xs[left]);
    }

    /** The highest the ground is between x0 and x1, px (the smallest y). */
    public double highestYPx(double x0, double x1) {
        double y = Math.min(groundYPx(x0), groundYPx(x1));
        for (int i = 0; i < xs.length; i++) {
            if (xs[i] > x0 && xs[i] < x1) {
                y = Math.min(y, ys[i]);
            }
        }
        return y;
    }

    /** The lowest the ground goes, px (the largest y). */
    public double lowestYPx() {
        double lowest = PixelScale.GROUND_TOP_PX;
        for (double y : ys) {
            lowest = Math.max(lowest, y);
        }
        return lowest;
    }

    /**
     * {@code body} placed on the ground under its start: moved up (or down) by the height of the
     * highest ground under any of its parts above the original's top, so that it stands on the
     * ground as it stands on the original's, no part inside it. The same body on level ground at
     * y = 190.
     */
    public BodyDefinition placed(BodyDefinition body) {
        double highest = Double.POSITIVE_INFINITY;
        for (BodyDefinition.Part part : body.parts()) {
            highest = Math.min(highest, highestYPx(part.xPx() - part.halfExtentX(), part.xPx() + part.halfExtentX()));
        }
        double dy = highest - PixelScale.GROUND_TOP_PX;
        if (dy == 0 || xs.length == 0) {
            return body;
        }
        List<BodyDefinition.Part> parts = body.parts().stream().map(p -> new BodyDefinition.Part(p.name(),
                p.widthPx(), p.heightPx(), p.xPx(), p.yPx() + dy, p.angle(), p.density())).toList();
        List<BodyDefinition.Joint> joints = body.joints().stream().map(j -> new BodyDefinition.Joint(j.name(),
                j.partA(), j.partB(), j.xPx(), j.yPx() + dy, j.drive(), j.limits())).toList();
        return new BodyDefinition(body.name(), parts, joints, body.tracked());
    }

    /**
     * Builds the ground into {@code world} as one static body: a convex polygon under each
     * sloping or level piece of the profile, down to {@link #THICKNESS_PX} below its lowest
     * point, and a level piece from the ground's left end to the first point and from the last
     * to its right end; vertical faces are the sides of the polygons beside them. Polygons, not
     * edges or chains: jbox2d's edge collision shares scratch objects between worlds.
     */
    public void build(World world, PixelScale scale, Surface surface) {
        Body ground = world.createBody(new BodyDef());
        double bottom = lowestYPx() + THICKNESS_PX;
        double firstX = xs.length == 0 ? START_END_PX : xs[0];
        double firstY = xs.length == 0 ? PixelScale.GROUND_TOP_PX : ys[0];
        double lastX = xs.length == 0 ? START_END_PX : xs[xs.length - 1];
        double lastY = xs.length == 0 ? PixelScale.GROUND_TOP_PX : ys[ys.length - 1];
        piece(ground, scale, surface, LEFT_PX, firstY, firstX, firstY, bottom);
        for (int i = 0; i + 1 < xs.length; i++) {
            if (xs[i + 1] > xs[i]) {
                piece(ground, scale, surface, xs[i], ys[i], xs[i + 1], ys[i + 1], bottom);
            }
        }
        piece(ground, scale, surface, lastX, lastY, RIGHT_PX, lastY, bottom);
    }

    private static void piece(Body ground, PixelScale scale, Surface surface, double x0, double y0, double x1,
                              double y1, double bottom) {
        if (!(x1 - x0 >= MIN_WIDTH_PX)) {
            return;
        }
        PolygonShape polygon = new PolygonShape();
        polygon.set(new Vec2[] {new Vec2(scale.x(x0), scale.y(bottom)), new Vec2(scale.x(x1), scale.y(bottom)),
                new Vec2(scale.x(x1), scale.y(y1)), new Vec2(scale.x(x0), scale.y(y0))}, 4);
        ground.createFixture(surface.fixture(polygon));
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Terrain t && t.name.equals(name) && t.seed == seed && t.points.equals(points)
                && t.features.equals(features);
    }

    @Override
    public int hashCode() {
        return Objects.hash(name, seed, points, features);
    }

    @Override
    public String toString() {
        return name;
    }
}
