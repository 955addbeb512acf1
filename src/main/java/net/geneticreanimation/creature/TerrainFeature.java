package net.geneticreanimation.creature;

import java.util.List;
import java.util.SplittableRandom;
import net.geneticreanimation.base.Keyed;

/**
 * The generators of a terrain file, by the name its lines use: each shapes the ground by an
 * offset from the base (y down, so a negative offset raises it), declares its parameters once
 * (name, range, default; the file's checks and docs/terrains.md read them) and says where the
 * offset bends or jumps. A new kind of ground is an entry here. Immutable and thread-safe.
 */
public enum TerrainFeature implements Keyed {
    /** Humps of one wavelength each, each of a random height in [amplitude / 2, amplitude], smooth where they meet. */
    HILLS("hills", "smooth seeded hills", List.of(Parameter.required("amplitude", 1, 300),
            Parameter.required("wavelength", 20, 10_000), from(), to())) {
        @Override
        double[] draw(double[] v, SplittableRandom random) {
            int humps = (int) Math.floor((v[3] - v[2]) / v[1]);
            double[] heights = new double[humps];
            for (int k = 0; k < humps; k++) {
                heights[k] = v[0] * (0.5 + 0.5 * random.nextDouble());
            }
            return heights;
        }

        @Override
        double offset(double[] v, double[] drawn, double x, boolean right) {
            if (x <= v[2] || x >= v[2] + drawn.length * v[1]) {
                return 0;
            }
            double along = (x - v[2]) / v[1];
            int hump = (int) Math.floor(along);
            double t = along - hump;
            return -drawn[hump] * (1 - StrictMath.cos(2 * Math.PI * t)) / 2;
        }

        @Override
        void bends(double[] v, double[] drawn, List<Double> xs) {
            step(xs, v[2], v[2] + drawn.length * v[1], v[1] / 16);
        }
    },
    /** Bumps of a random height in [0, height] every {@code spacing} px, straight between them. */
    ROUGH("rough", "small random bumps", List.of(Parameter.required("height", 0.5, 50),
            Parameter.optional("spacing", 2, 1000, 10), from(), to())) {
        @Override
        double[] draw(double[] v, SplittableRandom random) {
            int bumps = (int) Math.floor((v[3] - v[2]) / v[1]) + 1;
            double[] heights = new double[bumps];
            for (int k = 1; k < bumps - 1; k++) {
                heights[k] = v[0] * random.nextDouble();
            }
            return heights;
        }

        @Override
        double offset(double[] v, double[] drawn, double x, boolean right) {
            if (x <= v[2] || x >= v[2] + (drawn.length - 1) * v[1]) {
                return 0;
            }
            double along = (x - v[2]) / v[1];
            int k = (int) Math.floor(along);
            double t = along - k;
            return -(drawn[k] * (1 - t) + drawn[Math.min(k + 1, drawn.length - 1)] * t);
        }

        @Override
        void bends(double[] v, double[] drawn, List<Double> xs) {
            step(xs, v[2], v[2] + (drawn.length - 1) * v[1], v[1]);
        }
    },
    /** Steps each {@code height} px up and {@code width} px deep, the first at {@code from}. */
    STEPS_UP("steps-up", "a staircase up", stairs()) {
        @Override
        double offset(double[] v, double[] drawn, double x, boolean right) {
            return -v[0] * stepsBefore(v, x, right);
        }

        @Override
        void bends(double[] v, double[] drawn, List<Double> xs) {
            step(xs, v[3], v[3] + (v[2] - 1) * v[1], v[1]);
        }
    },
    /** Steps each {@code height} px down and {@code width} px deep, the first at {@code from}. */
    STEPS_DOWN("steps-down", "a staircase down", stairs()) {
        @Override
        double offset(double[] v, double[] drawn, double x, boolean right) {
            return v[0] * stepsBefore(v, x, right);
        }

        @Override
        void bends(double[] v, double[] drawn, List<Double> xs) {
            STEPS_UP.bends(v, drawn, xs);
        }
    },
    /** Pits {@code width} px wide and {@code depth} px deep, steep-sided, the first at {@code at}. */
    GAP("gap", "holes to cross", List.of(Parameter.required("width", 5, 1000), Parameter.optional("depth", 5, 1000, 200),
            at(), every(), count())) {
        @Override
        double offset(double[] v, double[] drawn, double x, boolean right) {
            return within(v[2], v[0], v[3], v[4], x, right) ? v[1] : 0;
        }

        @Override
        void bends(double[] v, double[] drawn, List<Double> xs) {
            edges(v[2], v[0], v[3], v[4], xs);
        }
    },
    /** Walls {@code height} px high and {@code width} px thick, the first at {@code at}. */
    HURDLE("hurdle", "low walls", List.of(Parameter.required("height", 1, 300), Parameter.optional("width", 2, 200, 6),
            at(), every(), count())) {
        @Override
        double offset(double[] v, double[] drawn, double x, boolean right) {
            return within(v[2], v[1], v[3], v[4], x, right) ? -v[0] : 0;
        }

        @Override
        void bends(double[] v, double[] drawn, List<Double> xs) {
            edges(v[2], v[1], v[3], v[4], xs);
        }
    },
    /** A straight incline of {@code grade} (rise per px: positive up to the right) from {@code from} to {@code to}. */
    SLOPE("slope", "an incline", List.of(Parameter.required("grade", -1, 1), from(), to())) {
        @Override
        double offset(double[] v, double[] drawn, double x, boolean right) {
            return -v[0] * (Math.min(Math.max(x, v[1]), v[2]) - v[1]);
        }

        @Override
        void bends(double[] v, double[] drawn, List<Double> xs) {
            xs.add(v[1]);
            xs.add(v[2]);
        }
    };

    /** The far end of the ground, px: no feature reaches beyond it. */
    static final double END_PX = Terrain.RIGHT_PX;

    private final String key;
    private final String description;
    private final List<Parameter> parameters;

    TerrainFeature(String key, String description, List<Parameter> parameters) {
        this.key = key;
        this.description = description;
        this.parameters = List.copyOf(parameters);
    }

    /**
     * One number of a generator line, {@code NAME VALUE}: its range, and its default (NaN when
     * the line must give it).
     */
    public record Parameter(String key, double min, double max, double defaultValue) {
        static Parameter required(String key, double min, double max) {
            return new Parameter(key, min, max, Double.NaN);
        }

        static Parameter optional(String key, double min, double max, double defaultValue) {
            return new Parameter(key, min, max, defaultValue);
        }

        /** Whether a line must give it. */
        public boolean required() {
            return Double.isNaN(defaultValue);
        }

        /** Whether it counts something: a whole number. */
        public boolean whole() {
            return key.equals("count");
        }
    }

    private static Parameter from() {
        return Parameter.optional("from", Terrain.START_END_PX, END_PX, -200);
    }

    private static Parameter to() {
        return Parameter.optional("to", Terrain.START_END_PX, END_PX, 20_000);
    }

    private static Parameter at() {
        return Parameter.required("at", Terrain.LEFT_PX, END_PX);
    }

    private static Parameter every() {
        return Parameter.optional("every", 0, 20_000, 0);
    }

    private static Parameter count() {
        return Parameter.optional("count", 1, 1000, 1);
    }

    private static List<Parameter> stairs() {
        return List.of(Parameter.required("height", 1, 200), Parameter.required("width", 5, 5000),
                Parameter.optional("count", 1, 1000, 10), from());
    }

    @Override
    public String key() {
        return key;
    }

    public String description() {
        return description;
    }

    /** Its parameters, in the order a line is written. */
    public List<Parameter> parameters() {
        return parameters;
    }

    /**
     * What is wrong with these values (in the order of {@link #parameters}, each already in its
     * range) taken together, or null: a feature must end within the ground and after it starts.
     */
    String problem(double[] v) {
        int fromIndex = indexOf("from");
        int toIndex = indexOf("to");
        if (fromIndex >= 0 && toIndex >= 0 && !(v[toIndex] > v[fromIndex])) {
            return "to (" + v[toIndex] + ") must be beyond from (" + v[fromIndex] + ")";
        }
        if (this == HILLS && v[3] - v[2] < v[1]) {
            return "to - from (" + (v[3] - v[2]) + ") must be at least one wavelength (" + v[1] + ")";
        }
        int atIndex = indexOf("at");
        if (atIndex >= 0 && v[atIndex] < Terrain.START_END_PX) {
            return (this == GAP ? "a gap under the start" : "the start inside the ground") + ": at (" + v[atIndex]
                    + ") must be at least " + Terrain.START_END_PX + ", where the start ends";
        }
        if (atIndex >= 0 && v[atIndex + 2] > 1 && !(v[atIndex + 1] > v[indexOf("width")])) {
            return "every (" + v[atIndex + 1] + ") must be more than the width when count is above 1";
        }
        double end = end(v);
        if (end > END_PX) {
            return "ends at x = " + end + ", beyond the ground's end at " + END_PX;
        }
        return null;
    }

    /** Where the feature ends, px. */
    double end(double[] v) {
        return switch (this) {
            case HILLS, ROUGH, SLOPE -> v[indexOf("to")];
            case STEPS_UP, STEPS_DOWN -> v[3] + v[2] * v[1];
            case GAP, HURDLE -> v[2] + (v[4] - 1) * v[3] + v[indexOf("width")];
        };
    }

    private int indexOf(String parameter) {
        for (int i = 0; i < parameters.size(); i++) {
            if (parameters.get(i).key().equals(parameter)) {
                return i;
            }
        }
        return -1;
    }

    /** What is random in it, drawn once from {@code random}; nothing by default. */
    double[] draw(double[] v, SplittableRandom random) {
        return new double[0];
    }

    /**
     * Its offset at {@code x}, px (y down): the limit from the right of {@code x} when
     * {@code right}, else from the left, so that a jump gives two points.
     */
    abstract double offset(double[] v, double[] drawn, double x, boolean right);

    /** Adds every x where the offset bends or jumps. */
    abstract void bends(double[] v, double[] drawn, List<Double> xs);

    private static void step(List<Double> xs, double from, double to, double spacing) {
        int n = (int) Math.round((to - from) / spacing);
        for (int k = 0; k <= n; k++) {
            xs.add(Math.min(to, from + k * spacing));
        }
        xs.add(to);
    }

    /** Steps climbed at x: v = height, width, count, from. */
    private static int stepsBefore(double[] v, double x, boolean right) {
        double along = (x - v[3]) / v[1];
        if (along < 0 || (along == 0 && !right)) {
            return 0;
        }
        int taken = (int) Math.floor(along) + 1;
        if (!right && along == Math.floor(along)) {
            taken--;
        }
        return (int) Math.min(v[2], taken);
    }

    /** Whether x lies in one of {@code count} intervals [at + k every, at + k every + width). */
    private static boolean within(double at, double width, double every, double count, double x, boolean right) {
        for (int k = 0; k < count; k++) {
            double a = at + k * every;
            double b = a + width;
            if (right ? x >= a && x < b : x > a && x <= b) {
                return true;
            }
        }
        return false;
    }

    private static void edges(double at, double width, double every, double count, List<Double> xs) {
        for (int k = 0; k < count; k++) {
            xs.add(at + k * every);
            xs.add(at + k * every + width);
        }
    }

    /** Every kind as "key (what it is)": for help texts. */
    public static String described() {
        return Keyed.described(List.of(values()), TerrainFeature::description, " and ");
    }
}
