package net.geneticreanimation.sim;

import java.util.List;
import java.util.Optional;
import java.util.SplittableRandom;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.creature.SensedBody;

/**
 * What turns a life into its fitness, by the name the {@code task} setting uses. Each task owns
 * its unit, its help, its check against the physics settings and its {@link Tally}, which a
 * {@link Trial} feeds after every sound step; docs/model.md gives the definitions and why.
 * {@link #DISTANCE} is the original's. A new task is an entry here. Immutable and thread-safe;
 * a tally belongs to one life.
 */
public enum Task implements Keyed {
    /** The original's: the tracked part's x displacement, start to end. */
    DISTANCE("distance", "px", "the tracked part's x displacement, start to end (the original's)") {
        @Override
        public Tally start(SensedBody body, PhysicsSettings settings) {
            double startX = body.xPx(body.tracked());
            return (b, work) -> b.xPx(b.tracked()) - startX;
        }
    },
    /**
     * The highest, once the body has settled, of its lowest point's height above the ground beneath
     * it ({@link JumpFromRest}); models 1 and 2: after {@link #JUMP_SETTLING_STEPS}, the lowest part centre's.
     */
    JUMP("jump", "px", "the highest, after settling, of the lowest part's height above the ground beneath it") {
        @Override
        public Tally start(SensedBody body, PhysicsSettings settings) {
            if (settings.model().jumpsFromRest()) {
                return new JumpFromRest();
            }
            return new Tally() {
                private int steps;
                private double highest;

                @Override
                public void step(SensedBody b) {
                    if (++steps <= JUMP_SETTLING_STEPS) {
                        return;
                    }
                    highest = Math.max(highest, clearancePx(b));
                }

                @Override
                public double fitness(SensedBody b, double workPx) {
                    return highest;
                }
            };
        }
    },
    /** The height the tracked part gained, start to end, px (y up). */
    CLIMB("climb", "px", "the height the tracked part gained, start to end, on a terrain that rises (default steps-up)") {
        @Override
        public Tally start(SensedBody body, PhysicsSettings settings) {
            double startY = body.yPx(body.tracked());
            return (b, work) -> startY - b.yPx(b.tracked());
        }

        @Override
        public Optional<String> defaultTerrain() {
            return Optional.of("steps-up");
        }

        @Override
        public Optional<String> problem(PhysicsSettings settings) {
            return settings.habitat().terrain().isFlat()
                    ? Optional.of("task climb needs a terrain that rises (such as steps-up): on flat ground"
                    + " no height can be gained")
                    : Optional.empty();
        }
    },
    /**
     * Sims' light following: a target on a seeded side at a seeded distance from the tracked part,
     * moved every {@code follow-period} steps; the mean speed towards the current target.
     */
    FOLLOW("follow", "px/s", "the mean speed towards a target that moves to a seeded side every follow-period steps") {
        @Override
        public Tally start(SensedBody body, PhysicsSettings settings) {
            return new FollowTally(body, settings.followPeriod(), settings.timeStep(), settings.followSeed());
        }
    },
    /** Distance over the work the drives did: px per 1000 kg·px²/s². */
    DISTANCE_PER_ENERGY("distance-per-energy", "px per 1000 kg px^2/s^2",
            "the tracked part's x displacement over the work the drives did (0 when they did none)") {
        @Override
        public Tally start(SensedBody body, PhysicsSettings settings) {
            double startX = body.xPx(body.tracked());
            return (b, workPx) -> workPx > MIN_WORK_PX ? (b.xPx(b.tracked()) - startX) / (workPx / WORK_UNIT_PX) : 0.0;
        }
    };

    /** Every task, in the order of help and the window. */
    public static final List<Task> ALL = List.of(values());
    /** Models 1 and 2: the steps {@link #JUMP} leaves out, meant for the start's drop (which lasts longer: docs/model.md). */
    public static final int JUMP_SETTLING_STEPS = 60;
    /** Model 3 on: how near the ground, px, the lowest point must stay to count as resting on it: {@link Gait#CLEARANCE_PX}. */
    public static final double JUMP_REST_PX = Gait.CLEARANCE_PX;
    /** Model 3 on: for how many steps in a row it must, before {@link #JUMP} counts: 0.5 s at the default step. */
    public static final int JUMP_REST_STEPS = 30;
    /** The work unit of {@link #DISTANCE_PER_ENERGY}, kg·px²/s²: about what an evolved worm's drives do in a second. */
    public static final double WORK_UNIT_PX = 1000;
    /** Less work than this, kg·px²/s², counts as none for {@link #DISTANCE_PER_ENERGY}. */
    public static final double MIN_WORK_PX = 1.0e-9;
    /** The follow target's distance from the tracked part when it moves, px: at least this... */
    public static final double FOLLOW_NEAR_PX = 150;
    /** ...and less than this. */
    public static final double FOLLOW_FAR_PX = 300;
    /** The default {@code follow-seed}, of the follow targets' sides and distances: the same for every life of a run. */
    public static final long FOLLOW_SEED = 0x7A46E7L;
    /** The default {@code follow-period}: 5 s at the default step. */
    public static final int DEFAULT_FOLLOW_PERIOD = 300;

    private final String key;
    private final String unit;
    private final String help;

    Task(String key, String unit, String help) {
        this.key = key;
        this.unit = unit;
        this.help = help;
    }

    @Override
    public String key() {
        return key;
    }

    /** The fitness's unit. */
    public String unit() {
        return unit;
    }

    public String help() {
        return help;
    }

    /** The tally of one life whose body is {@code body} at its start. */
    public abstract Tally start(SensedBody body, PhysicsSettings settings);

    /** Why this task cannot be run under {@code settings}, worded for a user; empty if it can. */
    public Optional<String> problem(PhysicsSettings settings) {
        return Optional.empty();
    }

    /** The shipped terrain the task runs on when the terrain is not given (empty: the default's flat ground). */
    public Optional<String> defaultTerrain() {
        return Optional.empty();
    }

    /** The task of {@code key}. */
    public static Optional<Task> ofKey(String key) {
        return Keyed.byKey(ALL, key);
    }

    /** Every task with its help, for the setting's help. */
    public static String described() {
        return Keyed.described(ALL, t -> t.help + ", " + t.unit, " or ");
    }

    /** The lowest part centre's height above the ground beneath it, px (y down: ground y − part y). */
    public static double clearancePx(SensedBody body) {
        double lowest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < body.parts(); i++) {
            double x = body.xPx(i);
            lowest = Math.min(lowest, body.groundYPx(x) - body.yPx(i));
        }
        return lowest;
    }

    /** The body's lowest point's height above the ground beneath its part, px: the lowest corner's, for a body of boxes. */
    public static double lowestPointClearancePx(SensedBody body) {
        double lowest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < body.parts(); i++) {
            lowest = Math.min(lowest, body.groundYPx(body.xPx(i)) - body.yPx(i) - body.depthBelowCentrePx(i));
        }
        return lowest;
    }

    /**
     * The follow seed of generation {@code generation}'s targets under {@code follow-varies=generation}:
     * drawn from {@code followSeed} by the recipe that draws a varying terrain ({@link Habitat#seedOfGeneration}).
     */
    public static long followSeedInGeneration(long followSeed, int generation) {
        return Habitat.seedOfGeneration(followSeed, 0x5eed7a26e7f011L, generation);
    }

    /** Where the follow target is, px along x, in the period {@code k} of a life whose tracked part was at {@code fromX} when it moved. */
    public static double followTargetXPx(long k, double fromX) {
        return followTargetXPx(FOLLOW_SEED, k, fromX);
    }

    /** As {@link #followTargetXPx(long, double)}, for the targets of the follow seed {@code seed}. */
    public static double followTargetXPx(long seed, long k, double fromX) {
        SplittableRandom random = new SplittableRandom(seed + k);
        double side = random.nextBoolean() ? 1 : -1;
        return fromX + side * (FOLLOW_NEAR_PX + random.nextDouble() * (FOLLOW_FAR_PX - FOLLOW_NEAR_PX));
    }

    /**
     * What one life has scored so far: fed after every sound step, asked for the fitness at the
     * end. Not thread-safe.
     */
    public interface Tally {
        /** After a sound step: the body as it is now. */
        default void step(SensedBody body) {
        }

        /** The fitness of the life whose body is now {@code body} and whose drives did {@code workPx}. */
        double fitness(SensedBody body, double workPx);

        /** The target the body is asked to reach now, px along x, or NaN if the task has none. */
        default double targetXPx() {
            return Double.NaN;
        }
    }

    /**
     * {@link #JUMP}'s tally from model 3 on: the highest {@link #lowestPointClearancePx} after the
     * first step at which the lowest point has been within {@link #JUMP_REST_PX} of the ground for
     * {@link #JUMP_REST_STEPS} steps in a row; 0 if it never was. The drop onto the ground and the
     * bounce after it are so left out for every body, however high it starts and whatever the
     * gravity.
     */
    static final class JumpFromRest implements Tally {
        private int resting;
        private double highest;

        @Override
        public void step(SensedBody body) {
            double clearance = lowestPointClearancePx(body);
            if (resting < JUMP_REST_STEPS) {
                resting = clearance <= JUMP_REST_PX ? resting + 1 : 0;
                return;
            }
            highest = Math.max(highest, clearance);
        }

        @Override
        public double fitness(SensedBody body, double workPx) {
            return highest;
        }
    }

    /** {@link #FOLLOW}'s tally: the distance along x closed towards the current target, over the time. */
    static final class FollowTally implements Tally {
        private final int period;
        private final double timeStep;
        private final long seed;
        private int steps;
        private long moves;
        private double targetX;
        private double lastDistance;
        private double closed;

        FollowTally(SensedBody body, int period, double timeStep, long seed) {
            this.period = period;
            this.timeStep = timeStep;
            this.seed = seed;
            aim(body.xPx(body.tracked()));
        }

        private void aim(double fromX) {
            targetX = followTargetXPx(seed, moves++, fromX);
            lastDistance = Math.abs(targetX - fromX);
        }

        @Override
        public void step(SensedBody body) {
            double x = body.xPx(body.tracked());
            double distance = Math.abs(targetX - x);
            closed += lastDistance - distance;
            lastDistance = distance;
            steps++;
            if (steps % period == 0) {
                aim(x);
            }
        }

        @Override
        public double fitness(SensedBody body, double workPx) {
            return steps == 0 ? 0.0 : closed / (steps * timeStep);
        }

        @Override
        public double targetXPx() {
            return targetX;
        }
    }
}
