package net.geneticreanimation.creature;

import java.util.List;
import net.geneticreanimation.base.Keyed;

/**
 * The kinds of input a brain can be given, by the name the {@code inputs} setting uses. Each
 * gives a fixed number of values for a body, scaled so that the brain's squashing
 * (tanh, which saturates beyond about ±2) still tells its values apart; docs/model.md gives
 * the reasons. Each kind owns its count, its read and the names of its values, so that a new
 * input is an entry here. {@link #HEIGHT} is the original's only input. Immutable and
 * thread-safe; {@link #read} allocates nothing.
 */
public enum SensorKind implements Keyed {
    /**
     * The original's: per joint, y(part A) − y(part B) in pixels (y down), a worm's joint i
     * y(segment i) − y(segment i+1); 10 px saturates.
     */
    HEIGHT("height", "per joint, the original's height differences") {
        @Override
        public int count(BodyDefinition body) {
            return body.jointCount();
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            for (int j = 0; j < body.joints(); j++) {
                inputs[k++] = body.yPx(body.jointPartA(j)) - body.yPx(body.jointPartB(j));
            }
            return k;
        }

        @Override
        public String label(BodyDefinition body, int k) {
            return "height at joint " + jointName(body, k);
        }
    },
    /** Per joint, the angle of part B relative to part A, radians in (−π, π]. */
    ANGLES("angles", "per joint, its bend") {
        @Override
        public int count(BodyDefinition body) {
            return body.jointCount();
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            for (int j = 0; j < body.joints(); j++) {
                inputs[k++] = wrap(body.angle(body.jointPartB(j)) - body.angle(body.jointPartA(j)));
            }
            return k;
        }

        @Override
        public String label(BodyDefinition body, int k) {
            return "angle of joint " + jointName(body, k);
        }
    },
    /** Per part, 1 while it touches the ground (or the wall), else 0. */
    CONTACT("contact", "per part, touching the ground") {
        @Override
        public int count(BodyDefinition body) {
            return body.partCount();
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            for (int i = 0; i < body.parts(); i++) {
                inputs[k++] = body.touchesGround(i) ? 1.0 : 0.0;
            }
            return k;
        }

        @Override
        public String label(BodyDefinition body, int k) {
            return body.isWorm() ? "ground contact of segment " + k : "ground contact of " + body.part(k - 1).name();
        }
    },
    /**
     * Two values: cos φ and sin φ of the body axis, the direction from the rear part's centre
     * (the first part) to the tracked one's (a worm's front segment), φ counter-clockwise from
     * rightwards as seen on screen (so sin φ > 0 while the front is higher than the rear); when
     * the first part is the tracked one, the tracked part's own axis.
     */
    HEADING("heading", "the body axis as cos and sin") {
        @Override
        public int count(BodyDefinition body) {
            return 2;
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            int front = body.tracked();
            int rear = body.headingRear();
            if (rear < 0) {
                inputs[k++] = StrictMath.cos(body.angle(front));
                inputs[k++] = -StrictMath.sin(body.angle(front));
                return k;
            }
            double dx = body.xPx(front) - body.xPx(rear);
            double up = body.yPx(rear) - body.yPx(front);
            double length = Math.sqrt(dx * dx + up * up);
            boolean defined = length > 0 && Double.isFinite(length);
            inputs[k++] = defined ? dx / length : 1.0;
            inputs[k++] = defined ? up / length : 0.0;
            return k;
        }

        @Override
        public String label(BodyDefinition body, int k) {
            return "heading " + (k == 1 ? "(cos)" : "(sin)");
        }
    },
    /** One value: sin(2π · step / sine-period), a clock the brain can entrain to. */
    SINE("sine", "a clock of period sine-period") {
        @Override
        public int count(BodyDefinition body) {
            return 1;
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            inputs[k++] = StrictMath.sin(TWO_PI * (step % sinePeriodSteps) / sinePeriodSteps);
            return k;
        }

        @Override
        public String label(BodyDefinition body, int k) {
            return "sine clock";
        }
    },
    /**
     * Three values: how far the ground lies below the tracked part's centre at
     * {@link #GROUND_AHEAD_PX} ahead of it (rightwards), px / 10: positive while the ground ahead is
     * below the part, negative where it rises above it.
     */
    GROUND_AHEAD("ground-ahead", "the ground's depth below the tracked part at 3 points ahead") {
        @Override
        public int count(BodyDefinition body) {
            return GROUND_AHEAD_PX.length;
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            int tracked = body.tracked();
            double x = body.xPx(tracked);
            double y = body.yPx(tracked);
            for (double ahead : GROUND_AHEAD_PX) {
                inputs[k++] = (body.groundYPx(x + ahead) - y) / 10;
            }
            return k;
        }

        @Override
        public String label(BodyDefinition body, int k) {
            return "ground " + (int) GROUND_AHEAD_PX[k - 1] + " px ahead";
        }
    },
    /**
     * The task's target (task=follow) in the tracked part's frame: its bearing from the part's
     * axis, radians in (−π, π] (original's sense), and its distance over 100 px; 0 and 0 when
     * the task has none.
     */
    TARGET("target", "bearing and distance to the follow target") {
        @Override
        public int count(BodyDefinition body) {
            return 2;
        }

        @Override
        int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k) {
            double target = body.targetXPx();
            int tracked = body.tracked();
            double dx = target - body.xPx(tracked);
            if (!Double.isFinite(dx)) {
                inputs[k++] = 0.0;
                inputs[k++] = 0.0;
                return k;
            }
            inputs[k++] = wrap((dx >= 0 ? 0.0 : Math.PI) - body.angle(tracked));
            inputs[k++] = Math.abs(dx) / TARGET_DISTANCE_SCALE_PX;
            return k;
        }

        @Override
        public String label(BodyDefinition body, int k) {
            return k == 1 ? "target bearing" : "target distance";
        }
    };

    /** The target's distance that {@link #TARGET} gives as 1, px. */
    public static final double TARGET_DISTANCE_SCALE_PX = 100;

    /** Where {@link #GROUND_AHEAD} looks, px ahead of the tracked part. */
    private static final double[] GROUND_AHEAD_PX = {30, 60, 120};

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

    /** How many values this kind gives for {@code body}. */
    public abstract int count(BodyDefinition body);

    /**
     * Writes this kind's values for {@code body} after {@code step} physics steps into
     * {@code inputs} from index {@code k} on; returns the index after the last one written.
     */
    abstract int read(SensedBody body, int step, int sinePeriodSteps, double[] inputs, int k);

    /**
     * The name of its value number {@code k} for {@code body}, counting from 1: a worm's "height
     * at joint 2", another body's "height at joint hip-front".
     */
    public abstract String label(BodyDefinition body, int k);

    /** Joint number {@code k} (from 1): a worm's by number, another body's by name. */
    private static String jointName(BodyDefinition body, int k) {
        return body.isWorm() ? Integer.toString(k) : body.joint(k - 1).name();
    }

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
