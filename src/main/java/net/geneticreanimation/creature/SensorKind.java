package net.geneticreanimation.creature;

import java.util.List;

/**
 * The kinds of input a brain can be given, by the name the {@code inputs} setting uses. Each
 * gives a fixed number of values for a body plan, scaled so that the brain's squashing
 * (tanh, which saturates beyond about ±2) still tells its values apart; docs/model.md gives
 * the reasons. Each kind owns its count, its read and the names of its values, so that a new
 * input is an entry here. {@link #HEIGHT} is the original's only input. Immutable and
 * thread-safe; {@link #read} allocates nothing.
 */
public enum SensorKind implements Keyed {
    /** The original's: per joint i, y(segment i) − y(segment i+1) in pixels (y down); 10 px saturates. */
    HEIGHT("height", "per joint, the original's height differences") {
        @Override
        public int count(BodyPlan body) {
            return body.joints();
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            for (int i = 0; i < body.segments() - 1; i++) {
                inputs[k++] = body.yPx(i) - body.yPx(i + 1);
            }
            return k;
        }

        @Override
        public String label(int k) {
            return "height at joint " + k;
        }
    },
    /** Per joint i, the angle of segment i+1 relative to segment i, radians in (−π, π]. */
    ANGLES("angles", "per joint, its bend") {
        @Override
        public int count(BodyPlan body) {
            return body.joints();
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            for (int i = 0; i < body.segments() - 1; i++) {
                inputs[k++] = wrap(body.angle(i + 1) - body.angle(i));
            }
            return k;
        }

        @Override
        public String label(int k) {
            return "angle of joint " + k;
        }
    },
    /** Per segment, 1 while it touches the ground (or the wall), else 0. */
    CONTACT("contact", "per segment, touching the ground") {
        @Override
        public int count(BodyPlan body) {
            return body.segments();
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            for (int i = 0; i < body.segments(); i++) {
                inputs[k++] = body.touchesGround(i) ? 1.0 : 0.0;
            }
            return k;
        }

        @Override
        public String label(int k) {
            return "ground contact of segment " + k;
        }
    },
    /**
     * Two values: cos φ and sin φ of the body axis, the direction from the rear segment's centre
     * to the front one's, φ counter-clockwise from rightwards as seen on screen (so sin φ > 0
     * while the front is higher than the rear).
     */
    HEADING("heading", "the body axis as cos and sin") {
        @Override
        public int count(BodyPlan body) {
            return 2;
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            int n = body.segments();
            double dx = body.xPx(n - 1) - body.xPx(0);
            double up = body.yPx(0) - body.yPx(n - 1);
            double length = Math.sqrt(dx * dx + up * up);
            boolean defined = length > 0 && Double.isFinite(length);
            inputs[k++] = defined ? dx / length : 1.0;
            inputs[k++] = defined ? up / length : 0.0;
            return k;
        }

        @Override
        public String label(int k) {
            return "heading " + (k == 1 ? "(cos)" : "(sin)");
        }
    },
    /** One value: sin(2π · step / sine-period), a clock the brain can entrain to. */
    SINE("sine", "a clock of period sine-period") {
        @Override
        public int count(BodyPlan body) {
            return 1;
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            inputs[k++] = StrictMath.sin(TWO_PI * (step % sinePeriodSteps) / sinePeriodSteps);
            return k;
        }

        @Override
        public String label(int k) {
            return "sine clock";
        }
    };

    /** Every kind, in declaration order. */
    public static final List<SensorKind> ALL = List.of(values());
    private static final double TWO_PI = 2 * Math.PI;

    private final String key;
    private final String description;

    SensorKind(String key, String description) {
        this.key = key;
        this.description = description;
    }

    /** The name the {@code inputs} setting uses. */
    @Override
    public String key() {
        return key;
    }

    /** What it gives, in a phrase, for help texts. */
    public String description() {
        return description;
    }

    /** How many values this kind gives for a body of {@code body}'s shape. */
    public abstract int count(BodyPlan body);

    /**
     * Writes this kind's values for {@code body} after {@code step} physics steps into
     * {@code inputs} from index {@code k} on; returns the index after the last one written.
     */
    abstract int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k);

    /** The name of its value number {@code k}, counting from 1: "height at joint 2". */
    public abstract String label(int k);

    /** Every kind as "key (what it gives)": for help texts. */
    public static String described() {
        return Keyed.described(ALL, SensorKind::description, ", ");
    }

    /** {@code radians} wrapped into (−π, π]. */
    static double wrap(double radians) {
        double a = radians % TWO_PI;
        if (a > Math.PI) {
            a -= TWO_PI;
        } else if (a <= -Math.PI) {
            a += TWO_PI;
        }
        return a;
    }
}
